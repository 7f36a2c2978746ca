<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexPlate" guid="{9bc111b0-34da-dd8b-7e19-89ed68405567}" description="Thin rectangular cantilever plate clamped to a hub in large prescribed motion, with dynamic stiffening (Jiang &amp; Li first-order coupling model)" author="FlexPlate developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="flexplate build.rs (quick-xml)" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="FlexPlate" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="kg/m2">
      <BaseUnit kg="1" m="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/m">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Discretization">
      <Enumeration>
        <Item name="finite_elements" value="1" description="ACM plate elements with bilinear membrane elements"/>
        <Item name="assumed_modes" value="2" description="products of beam functions (Yoo &amp; Chung 2001)"/>
        <Item name="fe_modes" value="3" description="the finite elements projected on their lowest n_modes modes plus the static correction"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="state changes and other events (verbose)"/>
    <Category name="logStatusWarning" description="messages of calls returning fmi2Warning"/>
    <Category name="logStatusDiscard" description="messages of calls returning fmi2Discard"/>
    <Category name="logStatusError" description="messages of calls returning fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="messages of calls returning fmi2Fatal (always logged)"/>
    <Category name="logAll" description="all of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="omega_1" valueReference="0" description="hub angular velocity about a1 (along the length at the default mount)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_2" valueReference="1" description="hub angular velocity about a2 (along the clamped edge at the default mount)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_3" valueReference="2" description="hub angular velocity about a3 (the plate normal at the default mount)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="domega_1" valueReference="3" description="hub angular acceleration about a1" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="domega_2" valueReference="4" description="hub angular acceleration about a2" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="domega_3" valueReference="5" description="hub angular acceleration about a3" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="accel_1" valueReference="6" description="acceleration a0 of the hub point O along a1 (pass a0 - g to include gravity)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="accel_2" valueReference="7" description="acceleration a0 of the hub point O along a2" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="accel_3" valueReference="8" description="acceleration a0 of the hub point O along a3" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="length" valueReference="9" description="plate length along b1 (root to free edge)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="width" valueReference="10" description="plate width along b2 (clamped edge)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="thickness" valueReference="11" description="plate thickness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="youngs_modulus" valueReference="12" description="Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="70000000000"/>
    </ScalarVariable>
    <ScalarVariable name="poisson_ratio" valueReference="13" description="Poisson&apos;s ratio, -1 &lt; nu &lt; 0.5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1" max="0.5" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="areal_density" valueReference="14" description="mass per unit area of the plate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m2" min="0" start="7.5"/>
    </ScalarVariable>
    <ScalarVariable name="hub_radius" valueReference="15" description="distance R from the plate-frame origin O_p to the clamped edge along b1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_position_1" valueReference="16" description="plate-frame origin O_p relative to O, a1 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_position_2" valueReference="17" description="plate-frame origin O_p relative to O, a2 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_position_3" valueReference="18" description="plate-frame origin O_p relative to O, a3 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_yaw" valueReference="19" description="plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): first angle, about z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_pitch" valueReference="20" description="plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): second angle, about y&apos;" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_roll" valueReference="21" description="plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): third angle, about x&apos;&apos;" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="n_elements_length" valueReference="22" description="finite elements along the length" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="200" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="n_elements_width" valueReference="23" description="finite elements across the width (even: a node line on the centreline)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="100" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_stiffening" valueReference="24" description="true: present model with the dynamic-stiffness terms; false: traditional model" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="discretization" valueReference="25" description="finite_elements (1), assumed_modes (2) or fe_modes (3, reduced order)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Discretization" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="n_modes_length" valueReference="26" description="assumed modes: clamped-free beam functions along the length" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="n_modes_width" valueReference="27" description="assumed modes: free-free beam functions across the width (1 and y included)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="n_modes" valueReference="28" description="fe_modes: free-vibration modes kept (plus the static correction of the hub loads)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="60" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh_alpha" valueReference="29" description="mass-proportional Rayleigh damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh_beta" valueReference="30" description="stiffness-proportional Rayleigh damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="max_internal_step" valueReference="31" description="largest internal (generalized-alpha) time step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="spectral_radius" valueReference="32" description="generalized-alpha spectral radius at infinite frequency: 1 = trapezoidal rule (no numerical damping), smaller values damp the unresolved in-plane modes that held inputs excite" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3" valueReference="33" description="u3 (along the plate normal b3) at the free-edge midpoint (x = R+L, y = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_corner_pos" valueReference="34" description="u3 at the free corner y = +W/2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_corner_neg" valueReference="35" description="u3 at the free corner y = -W/2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_position_1" valueReference="36" description="deformed free-edge midpoint relative to O, a1 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_position_2" valueReference="37" description="deformed free-edge midpoint relative to O, a2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_position_3" valueReference="38" description="deformed free-edge midpoint relative to O, a3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="root_force_1" valueReference="39" description="force of the plate on the hub along a1, rigid part included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root_force_2" valueReference="40" description="force of the plate on the hub along a2, rigid part included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root_force_3" valueReference="41" description="force of the plate on the hub along a3, rigid part included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root_moment_1" valueReference="42" description="moment about O of the plate on the hub, a1 component, rigid part included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root_moment_2" valueReference="43" description="moment about O of the plate on the hub, a2 component, rigid part included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root_moment_3" valueReference="44" description="moment about O of the plate on the hub, a3 component, rigid part included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root_force_elastic_1" valueReference="45" description="elastic part of root_force_1 (total minus rigid plate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root_force_elastic_2" valueReference="46" description="elastic part of root_force_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root_force_elastic_3" valueReference="47" description="elastic part of root_force_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root_moment_elastic_1" valueReference="48" description="elastic part of root_moment_1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root_moment_elastic_2" valueReference="49" description="elastic part of root_moment_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root_moment_elastic_3" valueReference="50" description="elastic part of root_moment_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="strain_energy" valueReference="51" description="elastic strain energy (membrane + bending)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="root_edge_moment_max" valueReference="52" description="largest |m_x| along the clamped edge: the bending moment per unit width at the root nodes, from the clamp&apos;s reactions" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="root_edge_force_mean" valueReference="53" description="membrane force n_x averaged over the clamped edge (tension positive; n_x itself is singular at the clamped-free corners)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="root_strain_max" valueReference="54" description="largest |strain_x| at the root on the surfaces z = +-h/2: |n_x mean|/A11 + (h/2) root_edge_moment_max/D11" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="root_stress_max" valueReference="55" description="largest |stress_x| at the root on the surfaces z = +-h/2: Q11 root_strain_max" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
