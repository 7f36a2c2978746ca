<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexPlate" guid="{6a30c111-c31c-b2d8-0e71-966e16cb285c}" description="Thin rectangular cantilever plate clamped to a hub in large prescribed motion, with dynamic stiffening (Jiang &amp; Li first-order coupling model)" author="FlexPlate developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="flexplate build.rs (quick-xml)" variableNamingConvention="flat">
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    <SimpleType name="Material">
      <Enumeration>
        <Item name="isotropic" value="1" description="homogeneous isotropic layer: youngs_modulus, poisson_ratio"/>
        <Item name="orthotropic" value="2" description="homogeneous orthotropic layer, material axes along b1, b2: modulus_1, modulus_2, shear_modulus_12, poisson_ratio_12"/>
      </Enumeration>
    </SimpleType>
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
    <ScalarVariable name="material" valueReference="14" description="isotropic (1: youngs_modulus, poisson_ratio) or orthotropic (2: modulus_1, modulus_2, shear_modulus_12, poisson_ratio_12, material axes along b1, b2)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Material" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="modulus_1" valueReference="15" description="orthotropic: Young&apos;s modulus E1 along b1 (with the four orthotropic defaults, material = orthotropic is the default isotropic plate: E1 = E2 = E, G12 = E/(2(1+nu)), nu12 = nu)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="70000000000"/>
    </ScalarVariable>
    <ScalarVariable name="modulus_2" valueReference="16" description="orthotropic: Young&apos;s modulus E2 along b2 (default E: see modulus_1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="70000000000"/>
    </ScalarVariable>
    <ScalarVariable name="shear_modulus_12" valueReference="17" description="orthotropic: in-plane shear modulus G12 (default E/(2(1+nu)): see modulus_1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="26923076923.076923"/>
    </ScalarVariable>
    <ScalarVariable name="poisson_ratio_12" valueReference="18" description="orthotropic: major Poisson&apos;s ratio nu12 (nu21 = nu12 E2/E1), |nu12| &lt; sqrt(modulus_1/modulus_2) (default nu: see modulus_1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="areal_density" valueReference="19" description="mass per unit area of the plate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m2" min="0" start="7.5"/>
    </ScalarVariable>
    <ScalarVariable name="hub_radius" valueReference="20" description="distance R from the plate-frame origin O_p to the clamped edge along b1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_position_1" valueReference="21" description="plate-frame origin O_p relative to O, a1 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_position_2" valueReference="22" description="plate-frame origin O_p relative to O, a2 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_position_3" valueReference="23" description="plate-frame origin O_p relative to O, a3 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_yaw" valueReference="24" description="plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): first angle, about z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_pitch" valueReference="25" description="plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): second angle, about y&apos;" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_roll" valueReference="26" description="plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): third angle, about x&apos;&apos;" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="n_elements_length" valueReference="27" description="finite elements along the length" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="200" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="n_elements_width" valueReference="28" description="finite elements across the width (even: a node line on the centreline)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="100" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_stiffening" valueReference="29" description="true: present model with the dynamic-stiffness terms; false: traditional model" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="discretization" valueReference="30" description="finite_elements (1), assumed_modes (2) or fe_modes (3, reduced order)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Discretization" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="n_modes_length" valueReference="31" description="assumed modes: clamped-free beam functions along the length" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="n_modes_width" valueReference="32" description="assumed modes: free-free beam functions across the width (1 and y included)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="n_modes" valueReference="33" description="fe_modes: free-vibration modes kept (plus the static correction of the hub loads)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="60" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh_alpha" valueReference="34" description="mass-proportional Rayleigh damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh_beta" valueReference="35" description="stiffness-proportional Rayleigh damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip_mass" valueReference="36" description="tip body: mass, a rigid body attached at (tip_x, tip_y) on the mid-plane (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip_inertia_1" valueReference="37" description="tip body: principal moment of inertia about its centre of mass, along b1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip_inertia_2" valueReference="38" description="tip body: principal moment of inertia about its centre of mass, along b2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip_inertia_3" valueReference="39" description="tip body: principal moment of inertia about its centre of mass, along b3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip_x" valueReference="40" description="tip body: attachment point&apos;s distance from the root along b1, 0 &lt; tip_x &lt;= length (checked only with a tip body; the default is the default length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tip_y" valueReference="41" description="tip body: attachment point&apos;s y, |tip_y| &lt;= width/2 (checked only with a tip body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio" valueReference="42" description="modal damping ratio of every mode of the plate at rest (clamped, hub at rest), kept as it is under spin; on top of the Rayleigh damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_1" valueReference="43" description="modal damping ratio of the lowest mode at rest where &gt; 0 (0: damping_ratio)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_2" valueReference="44" description="modal damping ratio of the second mode at rest where &gt; 0 (0: damping_ratio)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_3" valueReference="45" description="modal damping ratio of the third mode at rest where &gt; 0 (0: damping_ratio)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="max_internal_step" valueReference="46" description="largest internal (generalized-alpha) time step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="spectral_radius" valueReference="47" description="generalized-alpha spectral radius at infinite frequency: 1 = trapezoidal rule (no numerical damping), smaller values damp the unresolved in-plane modes that held inputs excite" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3" valueReference="48" description="u3 (along the plate normal b3) at the free-edge midpoint (x = R+L, y = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_corner_pos" valueReference="49" description="u3 at the free corner y = +W/2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_corner_neg" valueReference="50" description="u3 at the free corner y = -W/2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_position_1" valueReference="51" description="deformed free-edge midpoint relative to O, a1 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_position_2" valueReference="52" description="deformed free-edge midpoint relative to O, a2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_position_3" valueReference="53" description="deformed free-edge midpoint relative to O, a3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="root_force_1" valueReference="54" description="force of the plate on the hub along a1, rigid part included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root_force_2" valueReference="55" description="force of the plate on the hub along a2, rigid part included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root_force_3" valueReference="56" description="force of the plate on the hub along a3, rigid part included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root_moment_1" valueReference="57" description="moment about O of the plate on the hub, a1 component, rigid part included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root_moment_2" valueReference="58" description="moment about O of the plate on the hub, a2 component, rigid part included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root_moment_3" valueReference="59" description="moment about O of the plate on the hub, a3 component, rigid part included" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root_force_elastic_1" valueReference="60" description="elastic part of root_force_1 (total minus rigid plate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root_force_elastic_2" valueReference="61" description="elastic part of root_force_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root_force_elastic_3" valueReference="62" description="elastic part of root_force_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root_moment_elastic_1" valueReference="63" description="elastic part of root_moment_1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root_moment_elastic_2" valueReference="64" description="elastic part of root_moment_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root_moment_elastic_3" valueReference="65" description="elastic part of root_moment_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="strain_energy" valueReference="66" description="elastic strain energy (membrane + bending)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="root_edge_moment_max" valueReference="67" description="largest |m_x| along the clamped edge: the bending moment per unit width at the root nodes, from the clamp&apos;s reactions" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="root_edge_force_mean" valueReference="68" description="membrane force n_x averaged over the clamped edge (tension positive; n_x itself is singular at the clamped-free corners)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="root_strain_max" valueReference="69" description="largest |strain_x| at the root on the surfaces z = +-h/2: |n_x mean|/A11 + (h/2) root_edge_moment_max/D11" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="root_stress_max" valueReference="70" description="largest |stress_x| at the root on the surfaces z = +-h/2: Q11 root_strain_max" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
