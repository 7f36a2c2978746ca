<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FlexSpacecraft" instantiationToken="{30db92c7-b3d6-60e6-d3c9-5e36f045fde7}" description="Free rigid hub (spacecraft bus) carrying n_plates thin cantilever plates, driven by external torques and forces; hub and plates integrated together (FlexPlate&apos;s plate model, one Lagrangian)" author="FlexPlate developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="flexplate build.rs (quick-xml)" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="FlexSpacecraft" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="Discretization">
      <Item name="finite_elements" value="1" description="ACM plate elements with bilinear membrane elements"/>
      <Item name="assumed_modes" value="2" description="products of beam functions (Yoo &amp; Chung 2001)"/>
      <Item name="fe_modes" value="3" description="the finite elements projected on their lowest n_modes modes plus the static correction"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="state changes and other events (verbose)"/>
    <Category name="logStatusWarning" description="messages of calls returning fmi3Warning"/>
    <Category name="logStatusDiscard" description="messages of calls returning fmi3Discard"/>
    <Category name="logStatusError" description="messages of calls returning fmi3Error (always logged)"/>
    <Category name="logStatusFatal" description="messages of calls returning fmi3Fatal (always logged)"/>
    <Category name="logAll" description="all of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000000" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="torque_1" valueReference="0" description="external torque on the hub about O, a1 component" causality="input" variability="continuous" unit="N.m" start="0"/>
    <Float64 name="torque_2" valueReference="1" description="external torque on the hub about O, a2 component" causality="input" variability="continuous" unit="N.m" start="0"/>
    <Float64 name="torque_3" valueReference="2" description="external torque on the hub about O, a3 component" causality="input" variability="continuous" unit="N.m" start="0"/>
    <Float64 name="force_1" valueReference="3" description="external force on the hub at O, a1 component" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="force_2" valueReference="4" description="external force on the hub at O, a2 component" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="force_3" valueReference="5" description="external force on the hub at O, a3 component" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="hub_mass" valueReference="6" description="hub mass (its centre of mass is O), &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" start="50"/>
    <Float64 name="hub_inertia_11" valueReference="7" description="hub inertia tensor about O, J11" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" start="5"/>
    <Float64 name="hub_inertia_22" valueReference="8" description="hub inertia tensor about O, J22" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" start="5"/>
    <Float64 name="hub_inertia_33" valueReference="9" description="hub inertia tensor about O, J33" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" start="5"/>
    <Float64 name="hub_inertia_12" valueReference="10" description="hub inertia tensor about O, J12 = -integral of x y dm (the tensor must be positive definite)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0"/>
    <Float64 name="hub_inertia_13" valueReference="11" description="hub inertia tensor about O, J13 = -integral of x z dm" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0"/>
    <Float64 name="hub_inertia_23" valueReference="12" description="hub inertia tensor about O, J23 = -integral of y z dm" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0"/>
    <Int32 name="n_plates" valueReference="13" description="plates on the hub; plate k is the mounted plate turned about a3 by 2 pi (k - 1) / n_plates" causality="parameter" variability="fixed" initial="exact" min="1" max="4" start="2"/>
    <Float64 name="omega_start_1" valueReference="14" description="hub angular velocity at the start, a1 component (the plates start in their steady deflection at that spin)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0"/>
    <Float64 name="omega_start_2" valueReference="15" description="hub angular velocity at the start, a2 component" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0"/>
    <Float64 name="omega_start_3" valueReference="16" description="hub angular velocity at the start, a3 component" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0"/>
    <Float64 name="length" valueReference="17" description="plate length along b1 (root to free edge)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="1"/>
    <Float64 name="width" valueReference="18" description="plate width along b2 (clamped edge)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0.5"/>
    <Float64 name="thickness" valueReference="19" description="plate thickness" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0.0025"/>
    <Float64 name="youngs_modulus" valueReference="20" description="Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0" start="70000000000"/>
    <Float64 name="poisson_ratio" valueReference="21" description="Poisson&apos;s ratio, -1 &lt; nu &lt; 0.5" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1" max="0.5" start="0.3"/>
    <Float64 name="areal_density" valueReference="22" description="mass per unit area of the plate" causality="parameter" variability="fixed" initial="exact" unit="kg/m2" min="0" start="7.5"/>
    <Float64 name="hub_radius" valueReference="23" description="distance R from the plate-frame origin O_p to the clamped edge along b1" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0"/>
    <Float64 name="mount_position_1" valueReference="24" description="plate-frame origin O_p relative to O, a1 component" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="mount_position_2" valueReference="25" description="plate-frame origin O_p relative to O, a2 component" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="mount_position_3" valueReference="26" description="plate-frame origin O_p relative to O, a3 component" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="mount_yaw" valueReference="27" description="plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): first angle, about z" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="mount_pitch" valueReference="28" description="plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): second angle, about y&apos;" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Float64 name="mount_roll" valueReference="29" description="plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): third angle, about x&apos;&apos;" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Int32 name="n_elements_length" valueReference="30" description="finite elements along the length" causality="parameter" variability="fixed" initial="exact" min="1" max="200" start="8"/>
    <Int32 name="n_elements_width" valueReference="31" description="finite elements across the width (even: a node line on the centreline)" causality="parameter" variability="fixed" initial="exact" min="2" max="100" start="4"/>
    <Boolean name="dynamic_stiffening" valueReference="32" description="true: present model with the dynamic-stiffness terms; false: traditional model" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Enumeration name="discretization" valueReference="33" description="finite_elements (1), assumed_modes (2) or fe_modes (3, reduced order)" causality="parameter" variability="fixed" initial="exact" declaredType="Discretization" start="1"/>
    <Int32 name="n_modes_length" valueReference="34" description="assumed modes: clamped-free beam functions along the length" causality="parameter" variability="fixed" initial="exact" min="1" max="6" start="4"/>
    <Int32 name="n_modes_width" valueReference="35" description="assumed modes: free-free beam functions across the width (1 and y included)" causality="parameter" variability="fixed" initial="exact" min="1" max="6" start="3"/>
    <Int32 name="n_modes" valueReference="36" description="fe_modes: free-vibration modes kept (plus the static correction of the hub loads)" causality="parameter" variability="fixed" initial="exact" min="1" max="60" start="6"/>
    <Float64 name="rayleigh_alpha" valueReference="37" description="mass-proportional Rayleigh damping" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0" start="0"/>
    <Float64 name="rayleigh_beta" valueReference="38" description="stiffness-proportional Rayleigh damping" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0"/>
    <Float64 name="max_internal_step" valueReference="39" description="largest internal (generalized-alpha) time step" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="1" start="0.01"/>
    <Float64 name="spectral_radius" valueReference="40" description="generalized-alpha spectral radius at infinite frequency: 1 = trapezoidal rule (no numerical damping), smaller values damp the unresolved in-plane modes that held inputs excite" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.7"/>
    <Float64 name="omega_1" valueReference="41" description="hub angular velocity, a1 component" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="omega_2" valueReference="42" description="hub angular velocity, a2 component" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="omega_3" valueReference="43" description="hub angular velocity, a3 component" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="domega_1" valueReference="44" description="hub angular acceleration, a1 component" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="domega_2" valueReference="45" description="hub angular acceleration, a2 component" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="domega_3" valueReference="46" description="hub angular acceleration, a3 component" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="accel_1" valueReference="47" description="acceleration of O, a1 component (FlexPlate&apos;s a0)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="accel_2" valueReference="48" description="acceleration of O, a2 component" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="accel_3" valueReference="49" description="acceleration of O, a3 component" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="attitude_q0" valueReference="50" description="unit quaternion (scalar first) of the rotation taking a components to inertial e components, scalar part (a = e at t = 0)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="attitude_q1" valueReference="51" description="attitude quaternion, first vector component" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="attitude_q2" valueReference="52" description="attitude quaternion, second vector component" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="attitude_q3" valueReference="53" description="attitude quaternion, third vector component" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="position_1" valueReference="54" description="position of O, e1 component (0 at t = 0)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="position_2" valueReference="55" description="position of O, e2 component" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="position_3" valueReference="56" description="position of O, e3 component" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="velocity_1" valueReference="57" description="velocity of O, e1 component" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="velocity_2" valueReference="58" description="velocity of O, e2 component" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="velocity_3" valueReference="59" description="velocity of O, e3 component" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="tip_u3_1" valueReference="60" description="tip_u3 of plate 1 (u3 at its free-edge midpoint)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tip_u3_2" valueReference="61" description="tip_u3 of plate 2 (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tip_u3_3" valueReference="62" description="tip_u3 of plate 3 (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tip_u3_4" valueReference="63" description="tip_u3 of plate 4 (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="plates_force_1" valueReference="64" description="force of the plates on the hub, a1 component" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plates_force_2" valueReference="65" description="force of the plates on the hub, a2 component" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plates_force_3" valueReference="66" description="force of the plates on the hub, a3 component" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plates_moment_1" valueReference="67" description="moment of the plates on the hub about O, a1 component" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plates_moment_2" valueReference="68" description="moment of the plates on the hub about O, a2 component" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plates_moment_3" valueReference="69" description="moment of the plates on the hub about O, a3 component" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="angular_momentum_1" valueReference="70" description="the whole system&apos;s angular momentum about the inertial origin, e1 component" causality="output" variability="continuous" initial="calculated" unit="N.m.s"/>
    <Float64 name="angular_momentum_2" valueReference="71" description="the whole system&apos;s angular momentum, e2 component" causality="output" variability="continuous" initial="calculated" unit="N.m.s"/>
    <Float64 name="angular_momentum_3" valueReference="72" description="the whole system&apos;s angular momentum, e3 component" causality="output" variability="continuous" initial="calculated" unit="N.m.s"/>
    <Float64 name="linear_momentum_1" valueReference="73" description="the whole system&apos;s linear momentum, e1 component" causality="output" variability="continuous" initial="calculated" unit="N.s"/>
    <Float64 name="linear_momentum_2" valueReference="74" description="the whole system&apos;s linear momentum, e2 component" causality="output" variability="continuous" initial="calculated" unit="N.s"/>
    <Float64 name="linear_momentum_3" valueReference="75" description="the whole system&apos;s linear momentum, e3 component" causality="output" variability="continuous" initial="calculated" unit="N.s"/>
    <Float64 name="kinetic_energy" valueReference="76" description="the whole system&apos;s kinetic energy" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="strain_energy" valueReference="77" description="the plates&apos; elastic strain energy" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="total_energy" valueReference="78" description="kinetic plus strain energy (conserved without damping and external loads)" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="tip_u3_corner_pos_1" valueReference="79" description="u3 of plate 1 at its free corner y = +W/2" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tip_u3_corner_pos_2" valueReference="80" description="u3 of plate 2 at its free corner y = +W/2 (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tip_u3_corner_pos_3" valueReference="81" description="u3 of plate 3 at its free corner y = +W/2 (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tip_u3_corner_pos_4" valueReference="82" description="u3 of plate 4 at its free corner y = +W/2 (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tip_u3_corner_neg_1" valueReference="83" description="u3 of plate 1 at its free corner y = -W/2" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tip_u3_corner_neg_2" valueReference="84" description="u3 of plate 2 at its free corner y = -W/2 (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tip_u3_corner_neg_3" valueReference="85" description="u3 of plate 3 at its free corner y = -W/2 (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tip_u3_corner_neg_4" valueReference="86" description="u3 of plate 4 at its free corner y = -W/2 (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="plate_force_1_1" valueReference="87" description="force of plate 1 on the hub, a1 component" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plate_force_1_2" valueReference="88" description="force of plate 1 on the hub, a2 component" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plate_force_1_3" valueReference="89" description="force of plate 1 on the hub, a3 component" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plate_force_2_1" valueReference="90" description="force of plate 2 on the hub, a1 component (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plate_force_2_2" valueReference="91" description="force of plate 2 on the hub, a2 component (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plate_force_2_3" valueReference="92" description="force of plate 2 on the hub, a3 component (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plate_force_3_1" valueReference="93" description="force of plate 3 on the hub, a1 component (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plate_force_3_2" valueReference="94" description="force of plate 3 on the hub, a2 component (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plate_force_3_3" valueReference="95" description="force of plate 3 on the hub, a3 component (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plate_force_4_1" valueReference="96" description="force of plate 4 on the hub, a1 component (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plate_force_4_2" valueReference="97" description="force of plate 4 on the hub, a2 component (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plate_force_4_3" valueReference="98" description="force of plate 4 on the hub, a3 component (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="plate_moment_1_1" valueReference="99" description="moment of plate 1 on the hub about O, a1 component" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plate_moment_1_2" valueReference="100" description="moment of plate 1 on the hub about O, a2 component" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plate_moment_1_3" valueReference="101" description="moment of plate 1 on the hub about O, a3 component" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plate_moment_2_1" valueReference="102" description="moment of plate 2 on the hub about O, a1 component (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plate_moment_2_2" valueReference="103" description="moment of plate 2 on the hub about O, a2 component (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plate_moment_2_3" valueReference="104" description="moment of plate 2 on the hub about O, a3 component (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plate_moment_3_1" valueReference="105" description="moment of plate 3 on the hub about O, a1 component (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plate_moment_3_2" valueReference="106" description="moment of plate 3 on the hub about O, a2 component (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plate_moment_3_3" valueReference="107" description="moment of plate 3 on the hub about O, a3 component (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plate_moment_4_1" valueReference="108" description="moment of plate 4 on the hub about O, a1 component (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plate_moment_4_2" valueReference="109" description="moment of plate 4 on the hub about O, a2 component (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="plate_moment_4_3" valueReference="110" description="moment of plate 4 on the hub about O, a3 component (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="root_stress_max_1" valueReference="111" description="root_stress_max of plate 1: the largest |stress_x| at its root" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="root_stress_max_2" valueReference="112" description="root_stress_max of plate 2: the largest |stress_x| at its root (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="root_stress_max_3" valueReference="113" description="root_stress_max of plate 3: the largest |stress_x| at its root (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="root_stress_max_4" valueReference="114" description="root_stress_max of plate 4: the largest |stress_x| at its root (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="root_strain_max_1" valueReference="115" description="root_strain_max of plate 1: the largest |strain_x| at its root" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="root_strain_max_2" valueReference="116" description="root_strain_max of plate 2: the largest |strain_x| at its root (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="root_strain_max_3" valueReference="117" description="root_strain_max of plate 3: the largest |strain_x| at its root (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="root_strain_max_4" valueReference="118" description="root_strain_max of plate 4: the largest |strain_x| at its root (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated" unit="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="45" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="46" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="47" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="48" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="49" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies=""/>
    <Output valueReference="56" dependencies=""/>
    <Output valueReference="57" dependencies=""/>
    <Output valueReference="58" dependencies=""/>
    <Output valueReference="59" dependencies=""/>
    <Output valueReference="60" dependencies=""/>
    <Output valueReference="61" dependencies=""/>
    <Output valueReference="62" dependencies=""/>
    <Output valueReference="63" dependencies=""/>
    <Output valueReference="64" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="65" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="66" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="67" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="68" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="69" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="70" dependencies=""/>
    <Output valueReference="71" dependencies=""/>
    <Output valueReference="72" dependencies=""/>
    <Output valueReference="73" dependencies=""/>
    <Output valueReference="74" dependencies=""/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="77" dependencies=""/>
    <Output valueReference="78" dependencies=""/>
    <Output valueReference="79" dependencies=""/>
    <Output valueReference="80" dependencies=""/>
    <Output valueReference="81" dependencies=""/>
    <Output valueReference="82" dependencies=""/>
    <Output valueReference="83" dependencies=""/>
    <Output valueReference="84" dependencies=""/>
    <Output valueReference="85" dependencies=""/>
    <Output valueReference="86" dependencies=""/>
    <Output valueReference="87" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="88" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="89" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="90" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="91" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="92" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="93" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="94" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="95" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="96" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="97" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="98" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="99" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="100" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="101" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="102" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="103" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="104" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="105" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="106" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="107" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="108" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="109" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="110" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="111" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="112" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="113" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="114" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="115" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="116" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="117" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="118" dependencies="0 1 2 3 4 5"/>
    <InitialUnknown valueReference="41" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="42" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="43" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="44" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="45" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="46" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="47" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="48" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="49" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="50" dependencies=""/>
    <InitialUnknown valueReference="51" dependencies=""/>
    <InitialUnknown valueReference="52" dependencies=""/>
    <InitialUnknown valueReference="53" dependencies=""/>
    <InitialUnknown valueReference="54" dependencies=""/>
    <InitialUnknown valueReference="55" dependencies=""/>
    <InitialUnknown valueReference="56" dependencies=""/>
    <InitialUnknown valueReference="57" dependencies=""/>
    <InitialUnknown valueReference="58" dependencies=""/>
    <InitialUnknown valueReference="59" dependencies=""/>
    <InitialUnknown valueReference="60" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="61" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="62" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="63" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="64" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="65" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="66" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="67" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="68" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="69" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="70" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="71" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="72" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="73" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="74" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="75" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="76" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="77" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="78" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="79" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="80" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="81" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="82" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="83" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="84" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="85" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="86" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="87" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="88" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="89" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="90" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="91" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="92" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="93" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="94" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="95" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="96" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="97" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="98" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="99" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="100" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="101" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="102" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="103" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="104" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="105" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="106" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="107" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="108" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="109" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="110" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="111" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="112" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="113" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="114" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="115" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="116" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="117" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="118" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
  </ModelStructure>
</fmiModelDescription>
