<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexSpacecraft" guid="{bc7ced71-23ff-bb9d-5380-1cad29a13151}" description="Free rigid hub (spacecraft bus) carrying n_plates thin cantilever plates, driven by external torques and forces; hub and plates integrated together (FlexPlate&apos;s plate model, one Lagrangian)" author="FlexPlate developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="flexplate build.rs (quick-xml)" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="FlexSpacecraft" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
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
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <ScalarVariable name="torque_1" valueReference="0" description="external torque on the hub about O, a1 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_2" valueReference="1" description="external torque on the hub about O, a2 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_3" valueReference="2" description="external torque on the hub about O, a3 component" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force_1" valueReference="3" description="external force on the hub at O, a1 component" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force_2" valueReference="4" description="external force on the hub at O, a2 component" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force_3" valueReference="5" description="external force on the hub at O, a3 component" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_momentum_1" valueReference="6" description="angular momentum of the reaction wheels relative to the hub, a1 component (their gyroscopic term enters the hub&apos;s equation; their motor&apos;s reaction -dh/dt is the user&apos;s, through torque_1..3)" causality="input" variability="continuous">
      <Real unit="N.m.s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_momentum_2" valueReference="7" description="angular momentum of the reaction wheels relative to the hub, a2 component" causality="input" variability="continuous">
      <Real unit="N.m.s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_momentum_3" valueReference="8" description="angular momentum of the reaction wheels relative to the hub, a3 component" causality="input" variability="continuous">
      <Real unit="N.m.s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub_mass" valueReference="9" description="hub mass (its centre of mass is O), &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="hub_inertia_11" valueReference="10" description="hub inertia tensor about O, J11" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="hub_inertia_22" valueReference="11" description="hub inertia tensor about O, J22" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="hub_inertia_33" valueReference="12" description="hub inertia tensor about O, J33" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="hub_inertia_12" valueReference="13" description="hub inertia tensor about O, J12 = -integral of x y dm (the tensor must be positive definite)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub_inertia_13" valueReference="14" description="hub inertia tensor about O, J13 = -integral of x z dm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub_inertia_23" valueReference="15" description="hub inertia tensor about O, J23 = -integral of y z dm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="n_plates" valueReference="16" description="plates on the hub; plate k is the mounted plate turned about a3 by 2 pi (k - 1) / n_plates" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="omega_start_1" valueReference="17" description="hub angular velocity at the start, a1 component (the plates start in their steady deflection at that spin)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_start_2" valueReference="18" description="hub angular velocity at the start, a2 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_start_3" valueReference="19" description="hub angular velocity at the start, a3 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="length" valueReference="20" description="plate length along b1 (root to free edge)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="width" valueReference="21" description="plate width along b2 (clamped edge)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="thickness" valueReference="22" description="plate thickness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="youngs_modulus" valueReference="23" description="Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="70000000000"/>
    </ScalarVariable>
    <ScalarVariable name="poisson_ratio" valueReference="24" description="Poisson&apos;s ratio, -1 &lt; nu &lt; 0.5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1" max="0.5" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="material" valueReference="25" description="isotropic (1: youngs_modulus, poisson_ratio) or orthotropic (2: modulus_1, modulus_2, shear_modulus_12, poisson_ratio_12, material axes along b1, b2)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Material" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="modulus_1" valueReference="26" description="orthotropic: Young&apos;s modulus E1 along b1 (with the four orthotropic defaults, material = orthotropic is the default isotropic plate: E1 = E2 = E, G12 = E/(2(1+nu)), nu12 = nu)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="70000000000"/>
    </ScalarVariable>
    <ScalarVariable name="modulus_2" valueReference="27" description="orthotropic: Young&apos;s modulus E2 along b2 (default E: see modulus_1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="70000000000"/>
    </ScalarVariable>
    <ScalarVariable name="shear_modulus_12" valueReference="28" description="orthotropic: in-plane shear modulus G12 (default E/(2(1+nu)): see modulus_1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="26923076923.076923"/>
    </ScalarVariable>
    <ScalarVariable name="poisson_ratio_12" valueReference="29" description="orthotropic: major Poisson&apos;s ratio nu12 (nu21 = nu12 E2/E1), |nu12| &lt; sqrt(modulus_1/modulus_2) (default nu: see modulus_1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="areal_density" valueReference="30" description="mass per unit area of the plate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m2" min="0" start="7.5"/>
    </ScalarVariable>
    <ScalarVariable name="hub_radius" valueReference="31" description="distance R from the plate-frame origin O_p to the clamped edge along b1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_position_1" valueReference="32" description="plate-frame origin O_p relative to O, a1 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_position_2" valueReference="33" description="plate-frame origin O_p relative to O, a2 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_position_3" valueReference="34" description="plate-frame origin O_p relative to O, a3 component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_yaw" valueReference="35" description="plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): first angle, about z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_pitch" valueReference="36" description="plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): second angle, about y&apos;" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mount_roll" valueReference="37" description="plate-frame orientation C = Rz(yaw) Ry(pitch) Rx(roll): third angle, about x&apos;&apos;" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="n_elements_length" valueReference="38" description="finite elements along the length" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="200" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="n_elements_width" valueReference="39" description="finite elements across the width (even: a node line on the centreline)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="100" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_stiffening" valueReference="40" description="true: present model with the dynamic-stiffness terms; false: traditional model" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="discretization" valueReference="41" description="finite_elements (1), assumed_modes (2) or fe_modes (3, reduced order)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Discretization" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="n_modes_length" valueReference="42" description="assumed modes: clamped-free beam functions along the length" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="n_modes_width" valueReference="43" description="assumed modes: free-free beam functions across the width (1 and y included)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="n_modes" valueReference="44" description="fe_modes: free-vibration modes kept (plus the static correction of the hub loads)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="60" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh_alpha" valueReference="45" description="mass-proportional Rayleigh damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh_beta" valueReference="46" description="stiffness-proportional Rayleigh damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip_mass" valueReference="47" description="tip body: mass, a rigid body attached at (tip_x, tip_y) on the mid-plane (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip_inertia_1" valueReference="48" description="tip body: principal moment of inertia about its centre of mass, along b1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip_inertia_2" valueReference="49" description="tip body: principal moment of inertia about its centre of mass, along b2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip_inertia_3" valueReference="50" description="tip body: principal moment of inertia about its centre of mass, along b3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip_x" valueReference="51" description="tip body: attachment point&apos;s distance from the root along b1, 0 &lt; tip_x &lt;= length (checked only with a tip body; the default is the default length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tip_y" valueReference="52" description="tip body: attachment point&apos;s y, |tip_y| &lt;= width/2 (checked only with a tip body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio" valueReference="53" description="modal damping ratio of every mode of the plate at rest (clamped, hub at rest), kept as it is under spin; on top of the Rayleigh damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_1" valueReference="54" description="modal damping ratio of the lowest mode at rest where &gt; 0 (0: damping_ratio)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_2" valueReference="55" description="modal damping ratio of the second mode at rest where &gt; 0 (0: damping_ratio)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_3" valueReference="56" description="modal damping ratio of the third mode at rest where &gt; 0 (0: damping_ratio)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="max_internal_step" valueReference="57" description="largest internal (generalized-alpha) time step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="spectral_radius" valueReference="58" description="generalized-alpha spectral radius at infinite frequency: 1 = trapezoidal rule (no numerical damping), smaller values damp the unresolved in-plane modes that held inputs excite" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="omega_1" valueReference="59" description="hub angular velocity, a1 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_2" valueReference="60" description="hub angular velocity, a2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_3" valueReference="61" description="hub angular velocity, a3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="domega_1" valueReference="62" description="hub angular acceleration, a1 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="domega_2" valueReference="63" description="hub angular acceleration, a2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="domega_3" valueReference="64" description="hub angular acceleration, a3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="accel_1" valueReference="65" description="acceleration of O, a1 component (FlexPlate&apos;s a0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="accel_2" valueReference="66" description="acceleration of O, a2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="accel_3" valueReference="67" description="acceleration of O, a3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_q0" valueReference="68" description="unit quaternion (scalar first) of the rotation taking a components to inertial e components, scalar part (a = e at t = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_q1" valueReference="69" description="attitude quaternion, first vector component" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_q2" valueReference="70" description="attitude quaternion, second vector component" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="attitude_q3" valueReference="71" description="attitude quaternion, third vector component" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="position_1" valueReference="72" description="position of O, e1 component (0 at t = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_2" valueReference="73" description="position of O, e2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_3" valueReference="74" description="position of O, e3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_1" valueReference="75" description="velocity of O, e1 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_2" valueReference="76" description="velocity of O, e2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_3" valueReference="77" description="velocity of O, e3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_1" valueReference="78" description="tip_u3 of plate 1 (u3 at its free-edge midpoint)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_2" valueReference="79" description="tip_u3 of plate 2 (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_3" valueReference="80" description="tip_u3 of plate 3 (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_4" valueReference="81" description="tip_u3 of plate 4 (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="plates_force_1" valueReference="82" description="force of the plates on the hub, a1 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plates_force_2" valueReference="83" description="force of the plates on the hub, a2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plates_force_3" valueReference="84" description="force of the plates on the hub, a3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plates_moment_1" valueReference="85" description="moment of the plates on the hub about O, a1 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plates_moment_2" valueReference="86" description="moment of the plates on the hub about O, a2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plates_moment_3" valueReference="87" description="moment of the plates on the hub about O, a3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="angular_momentum_1" valueReference="88" description="the whole system&apos;s angular momentum about the inertial origin, e1 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_momentum_2" valueReference="89" description="the whole system&apos;s angular momentum, e2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="angular_momentum_3" valueReference="90" description="the whole system&apos;s angular momentum, e3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="linear_momentum_1" valueReference="91" description="the whole system&apos;s linear momentum, e1 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="linear_momentum_2" valueReference="92" description="the whole system&apos;s linear momentum, e2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="linear_momentum_3" valueReference="93" description="the whole system&apos;s linear momentum, e3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="kinetic_energy" valueReference="94" description="the whole system&apos;s kinetic energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="strain_energy" valueReference="95" description="the plates&apos; elastic strain energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="total_energy" valueReference="96" description="kinetic plus strain energy (conserved without damping and external loads)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_corner_pos_1" valueReference="97" description="u3 of plate 1 at its free corner y = +W/2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_corner_pos_2" valueReference="98" description="u3 of plate 2 at its free corner y = +W/2 (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_corner_pos_3" valueReference="99" description="u3 of plate 3 at its free corner y = +W/2 (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_corner_pos_4" valueReference="100" description="u3 of plate 4 at its free corner y = +W/2 (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_corner_neg_1" valueReference="101" description="u3 of plate 1 at its free corner y = -W/2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_corner_neg_2" valueReference="102" description="u3 of plate 2 at its free corner y = -W/2 (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_corner_neg_3" valueReference="103" description="u3 of plate 3 at its free corner y = -W/2 (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip_u3_corner_neg_4" valueReference="104" description="u3 of plate 4 at its free corner y = -W/2 (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="plate_force_1_1" valueReference="105" description="force of plate 1 on the hub, a1 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plate_force_1_2" valueReference="106" description="force of plate 1 on the hub, a2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plate_force_1_3" valueReference="107" description="force of plate 1 on the hub, a3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plate_force_2_1" valueReference="108" description="force of plate 2 on the hub, a1 component (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plate_force_2_2" valueReference="109" description="force of plate 2 on the hub, a2 component (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plate_force_2_3" valueReference="110" description="force of plate 2 on the hub, a3 component (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plate_force_3_1" valueReference="111" description="force of plate 3 on the hub, a1 component (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plate_force_3_2" valueReference="112" description="force of plate 3 on the hub, a2 component (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plate_force_3_3" valueReference="113" description="force of plate 3 on the hub, a3 component (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plate_force_4_1" valueReference="114" description="force of plate 4 on the hub, a1 component (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plate_force_4_2" valueReference="115" description="force of plate 4 on the hub, a2 component (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plate_force_4_3" valueReference="116" description="force of plate 4 on the hub, a3 component (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="plate_moment_1_1" valueReference="117" description="moment of plate 1 on the hub about O, a1 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plate_moment_1_2" valueReference="118" description="moment of plate 1 on the hub about O, a2 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plate_moment_1_3" valueReference="119" description="moment of plate 1 on the hub about O, a3 component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plate_moment_2_1" valueReference="120" description="moment of plate 2 on the hub about O, a1 component (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plate_moment_2_2" valueReference="121" description="moment of plate 2 on the hub about O, a2 component (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plate_moment_2_3" valueReference="122" description="moment of plate 2 on the hub about O, a3 component (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plate_moment_3_1" valueReference="123" description="moment of plate 3 on the hub about O, a1 component (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plate_moment_3_2" valueReference="124" description="moment of plate 3 on the hub about O, a2 component (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plate_moment_3_3" valueReference="125" description="moment of plate 3 on the hub about O, a3 component (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plate_moment_4_1" valueReference="126" description="moment of plate 4 on the hub about O, a1 component (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plate_moment_4_2" valueReference="127" description="moment of plate 4 on the hub about O, a2 component (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plate_moment_4_3" valueReference="128" description="moment of plate 4 on the hub about O, a3 component (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root_stress_max_1" valueReference="129" description="root_stress_max of plate 1: the largest |stress_x| at its root" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="root_stress_max_2" valueReference="130" description="root_stress_max of plate 2: the largest |stress_x| at its root (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="root_stress_max_3" valueReference="131" description="root_stress_max of plate 3: the largest |stress_x| at its root (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="root_stress_max_4" valueReference="132" description="root_stress_max of plate 4: the largest |stress_x| at its root (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="root_strain_max_1" valueReference="133" description="root_strain_max of plate 1: the largest |strain_x| at its root" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="root_strain_max_2" valueReference="134" description="root_strain_max of plate 2: the largest |strain_x| at its root (0 when n_plates &lt; 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="root_strain_max_3" valueReference="135" description="root_strain_max of plate 3: the largest |strain_x| at its root (0 when n_plates &lt; 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="root_strain_max_4" valueReference="136" description="root_strain_max of plate 4: the largest |strain_x| at its root (0 when n_plates &lt; 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="89" dependencies="7 8 9"/>
      <Unknown index="90" dependencies="7 8 9"/>
      <Unknown index="91" dependencies="7 8 9"/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="89" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="90" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="91" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
