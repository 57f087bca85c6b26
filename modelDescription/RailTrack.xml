<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RailTrack" instantiationToken="{5d2e7c91-8a4b-4f3e-b6d0-1e2f3a4b5c63}" description="Two Timoshenko rails on discrete pads, sleepers and ballast with the nonlinear Hertz contact of up to eight wheels (thesis 3.3-3.5): inputs per wheel position, contact-point displacement and rate (and optionally its free acceleration and mobility); outputs the step-averaged contact force and the rest z each wheel must send. Contract: documentation/INTERFACE.md" generationTool="railfmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="RailTrack" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="N/m3">
      <BaseUnit kg="1" m="-2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Time" unit="s"/>
    <Float64Type name="Length" unit="m"/>
    <Float64Type name="Velocity" unit="m/s"/>
    <Float64Type name="Acceleration" unit="m/s2"/>
    <Float64Type name="Force" unit="N"/>
    <Float64Type name="Mass" unit="kg"/>
    <Float64Type name="Stiffness" unit="N/m"/>
    <Float64Type name="Inertia" unit="kg.m2"/>
    <Float64Type name="Damping" unit="N.s/m"/>
    <Float64Type name="Pressure" unit="Pa"/>
    <Float64Type name="MassPerLength" unit="kg/m"/>
    <Float64Type name="Area" unit="m2"/>
    <Float64Type name="SecondMomentOfArea" unit="m4"/>
    <Float64Type name="Wavenumber" unit="1/m"/>
    <Float64Type name="CubicStiffness" unit="N/m3"/>
    <EnumerationType name="Settings" description="numerical settings, as the CLI's `settings`">
      <Item name="thesis" value="1" description="the thesis' procedure: 100 modes per rail, dt = 4.615e-5 s, full rotary inertia, the printed G = 8.1e9 Pa (thesis sec. 3.5, 4.2); not converged"/>
      <Item name="converged" value="2" description="the recommended model (default): 400 modes per rail with the static correction of the rest, rotation condensed above 10 kHz, dt = 3e-5 s, steel's G = 8.1e10 Pa"/>
    </EnumerationType>
    <EnumerationType name="TrackPreset" description="track table the unset track parameters follow">
      <Item name="thesis_4_3" value="1" description="Table 4.3 (the freight-car track of sec. 4.3)"/>
      <Item name="thesis_4_1" value="2" description="Table 4.1 (the Sun-Dhanasekar validation track)"/>
    </EnumerationType>
    <EnumerationType name="SupportLaw" description="railpad or ballast law">
      <Item name="linear" value="1" description="linear spring-damper"/>
      <Item name="nonlinear" value="2" description="nonlinear law (pad eq. 3.40-3.41, ballast eq. 3.43-3.44)"/>
    </EnumerationType>
    <EnumerationType name="ForceLaw" description="how a nonlinear stiffness K(z) becomes a force">
      <Item name="tangent" value="1" description="F = integral of K from 0 to z (K is the tangent stiffness)"/>
      <Item name="secant" value="2" description="F = K(z) z, as eq. 3.59 reads literally"/>
    </EnumerationType>
    <EnumerationType name="FlatShape" description="wheel-flat geometry">
      <Item name="haversine" value="1" description="eq. 3.50: r = D/2 (1 - cos 2 pi x / L)"/>
      <Item name="chord" value="2" description="a fresh flat: the chord of length L"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="initialization, steps refused, FMU states (debug logging)"/>
    <Category name="logStatusError" description="errors: the message names the function and the variable"/>
    <Category name="logStatusFatal" description="internal errors (a contained panic)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.02" stepSize="0.0001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="simulation time" declaredType="Time"/>
    <Enumeration name="settings" valueReference="1" causality="parameter" variability="fixed" description="numerical settings (modes, internal step, rotary cut-off, shear modulus) unless modes / internal_step_s / track_rail_shear_modulus_pa are set" declaredType="Settings" start="2"/>
    <Enumeration name="track_preset" valueReference="2" causality="parameter" variability="fixed" description="track table: the unset track_* parameters follow it" declaredType="TrackPreset" start="1"/>
    <Float64 name="track_rail_mass_kg_m" valueReference="3" causality="parameter" variability="fixed" description="rail mass per unit length m_r (kg/m)" declaredType="MassPerLength" min="1.0" max="500.0" start="60.64"/>
    <Float64 name="track_rail_youngs_modulus_pa" valueReference="4" causality="parameter" variability="fixed" description="rail Young's modulus E (Pa)" declaredType="Pressure" min="1000000000.0" max="1000000000000.0" start="207000000000.0"/>
    <Float64 name="track_rail_second_moment_m4" valueReference="5" causality="parameter" variability="fixed" description="rail second moment of area I (m4)" declaredType="SecondMomentOfArea" min="1e-7" max="0.01" start="2.94e-5"/>
    <Float64 name="track_rail_area_m2" valueReference="6" causality="parameter" variability="fixed" description="rail cross-section area A (m2)" declaredType="Area" min="0.0001" max="0.1" start="0.00777"/>
    <Float64 name="track_rail_shear_modulus_pa" valueReference="7" causality="parameter" variability="fixed" description="rail shear modulus G (printed 8.1e9; steel 8.1e10) (Pa)" declaredType="Pressure" min="100000000.0" max="1000000000000.0" start="81000000000.0"/>
    <Float64 name="track_rail_shear_coefficient" valueReference="8" causality="parameter" variability="fixed" description="Timoshenko shear coefficient kappa (-)" min="0.01" max="1.0" start="0.34"/>
    <Float64 name="track_foundation_shear_n" valueReference="9" causality="parameter" variability="fixed" description="Pasternak shear-layer parameter k_1 under each rail (N)" declaredType="Force" min="0.0" max="1000000000.0" start="666870.0"/>
    <Float64 name="track_sleeper_mass_kg" valueReference="10" causality="parameter" variability="fixed" description="sleeper mass M_s (kg)" declaredType="Mass" min="1.0" max="5000.0" start="250.0"/>
    <Float64 name="track_sleeper_roll_inertia_kg_m2" valueReference="11" causality="parameter" variability="fixed" description="sleeper roll inertia J_s (kg.m2)" declaredType="Inertia" min="0.1" max="10000.0" start="90.0"/>
    <Float64 name="track_pad_stiffness_n_m" valueReference="12" causality="parameter" variability="fixed" description="linear railpad stiffness (N/m)" declaredType="Stiffness" min="100000.0" max="100000000000.0" start="140000000.0"/>
    <Float64 name="track_pad_damping_n_s_m" valueReference="13" causality="parameter" variability="fixed" description="linear railpad damping (N.s/m)" declaredType="Damping" min="0.0" max="100000000.0" start="45000.0"/>
    <Float64 name="track_ballast_stiffness_n_m" valueReference="14" causality="parameter" variability="fixed" description="linear ballast stiffness per rail seat (N/m)" declaredType="Stiffness" min="100000.0" max="100000000000.0" start="40000000.0"/>
    <Float64 name="track_ballast_damping_n_s_m" valueReference="15" causality="parameter" variability="fixed" description="linear ballast damping per rail seat (N.s/m)" declaredType="Damping" min="0.0" max="100000000.0" start="50000.0"/>
    <Float64 name="track_pad_k0_n_m" valueReference="16" causality="parameter" variability="fixed" description="unloaded railpad stiffness k_0 (eq. 3.40) (N/m)" declaredType="Stiffness" min="100000.0" max="100000000000.0" start="115200000.0"/>
    <Float64 name="track_pad_exponent_1_m" valueReference="17" causality="parameter" variability="fixed" description="railpad stiffening exponent b (eq. 3.40) (1/m)" declaredType="Wavenumber" min="0.0" max="1000000.0" start="7490.0"/>
    <Float64 name="track_pad_loss_factor" valueReference="18" causality="parameter" variability="fixed" description="railpad loss factor eta_1 (eq. 3.41) (-)" min="0.0" max="10.0" start="0.25"/>
    <Float64 name="track_ballast_k0_n_m" valueReference="19" causality="parameter" variability="fixed" description="ballast stiffness constant term (eq. 3.43) (N/m)" declaredType="Stiffness" min="100000.0" max="100000000000.0" start="22750000.0"/>
    <Float64 name="track_ballast_k2_n_m3" valueReference="20" causality="parameter" variability="fixed" description="ballast stiffness quadratic coefficient (eq. 3.43) (N/m3)" declaredType="CubicStiffness" min="0.0" max="1e20" start="260000000000000.0"/>
    <Float64 name="track_ballast_loss_factor" valueReference="21" causality="parameter" variability="fixed" description="ballast loss factor eta_2 (eq. 3.44) (-)" min="0.0" max="10.0" start="1.0"/>
    <Float64 name="track_length_m" valueReference="22" causality="parameter" variability="fixed" description="rail length L between the simple supports (m)" declaredType="Length" min="1.0" max="1000.0" start="60.0"/>
    <Int32 name="track_sleepers" valueReference="23" causality="parameter" variability="fixed" description="number of sleepers N (1)" min="1" max="2000" start="100"/>
    <Float64 name="track_sleeper_spacing_m" valueReference="24" causality="parameter" variability="fixed" description="sleeper spacing (m)" declaredType="Length" min="0.1" max="5.0" start="0.6"/>
    <Float64 name="track_first_sleeper_m" valueReference="25" causality="parameter" variability="fixed" description="position of the first sleeper (m)" declaredType="Length" min="0.001" max="100.0" start="0.3"/>
    <Float64 name="track_half_pad_gauge_m" valueReference="26" causality="parameter" variability="fixed" description="half distance between the left and right railpads L_s (m)" declaredType="Length" min="0.1" max="2.0" start="0.8"/>
    <Enumeration name="pad_law" valueReference="27" causality="parameter" variability="fixed" description="railpad law" declaredType="SupportLaw" start="2"/>
    <Enumeration name="ballast_law" valueReference="28" causality="parameter" variability="fixed" description="ballast law" declaredType="SupportLaw" start="2"/>
    <Enumeration name="force_law" valueReference="29" causality="parameter" variability="fixed" description="force of the nonlinear laws" declaredType="ForceLaw" start="1"/>
    <Int32 name="modes" valueReference="30" causality="parameter" variability="fixed" description="deflection modes per rail; 0 = from settings (with the static correction, at least one per sleeper)" min="0" max="20000" start="0"/>
    <Float64 name="internal_step_s" valueReference="31" causality="parameter" variability="fixed" description="largest internal RK4 step; 0 = from settings. A communication step h is cut into ceil(h/dt) steps (at most 200000); an unstable step is refused at exitInitializationMode with the largest stable one" declaredType="Time" min="0.0" max="0.001" start="0.0"/>
    <Float64 name="hertz_constant_n_m1_5" valueReference="32" causality="parameter" variability="fixed" description="Hertz constant C_H of P = C_H d^1.5 (eq. 3.47) (N/m^1.5)" min="100000000.0" max="10000000000000.0" start="87000000000.0"/>
    <Float64 name="speed_m_s" valueReference="33" causality="parameter" variability="fixed" description="speed at which the track moves each wheel from its input x across a step" declaredType="Velocity" min="0.01" max="150.0" start="27.77777777777778"/>
    <Float64 name="observe_x_m" valueReference="34" causality="parameter" variability="fixed" description="rail position of the observation point" declaredType="Length" min="0.0" max="1000.0" start="30.0"/>
    <Int32 name="observe_sleeper" valueReference="35" causality="parameter" variability="fixed" description="observation sleeper (1-based)" min="1" max="2000" start="50"/>
    <Boolean name="wheel_active_1L" valueReference="36" causality="parameter" variability="fixed" description="slot 1L (rail L): false = no wheel, no load, no contact" start="true"/>
    <Float64 name="static_load_1L_n" valueReference="37" causality="parameter" variability="fixed" description="static wheel load the initial state carries" declaredType="Force" min="0.0" max="1000000.0" start="103000.0"/>
    <Float64 name="flat_length_1L_m" valueReference="38" causality="parameter" variability="fixed" description="a flat the track applies to this wheel (0 = none): for a vehicle without a flat model" declaredType="Length" min="0.0" max="0.5" start="0.0"/>
    <Float64 name="flat_depth_1L_m" valueReference="39" causality="parameter" variability="fixed" description="its depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Enumeration name="flat_shape_1L" valueReference="40" causality="parameter" variability="fixed" description="its shape" declaredType="FlatShape" start="1"/>
    <Float64 name="flat_x_1L_m" valueReference="41" causality="parameter" variability="fixed" description="rail position where the flat's centre first touches the rail; it recurs every 2 pi R of travel" declaredType="Length" min="-1000.0" max="1000.0" start="30.0"/>
    <Float64 name="wheel_radius_1L_m" valueReference="42" causality="parameter" variability="fixed" description="wheel radius (for the flats the track applies)" declaredType="Length" min="0.1" max="1.5" start="0.475"/>
    <Float64 name="x_1L_m" valueReference="43" causality="input" variability="continuous" description="wheel position on the rail; until the first doStep it places the wheel (the initial state follows it), after it the track moves the wheel at speed_m_s itself: a set x must agree with that position within 1 mm and is not taken" declaredType="Length" start="36.43"/>
    <Float64 name="z_1L_m" valueReference="44" causality="input" variability="continuous" description="contact-point displacement, down positive, from the point where wheel and undeformed rail just touch (wheel minus its flat profile); at rest: rest_z" declaredType="Length" min="-0.05" max="0.05" start="0.001072676803755209"/>
    <Float64 name="zdot_1L_m_s" valueReference="45" causality="input" variability="continuous" description="its rate" declaredType="Velocity" min="-50.0" max="50.0" start="0.008647803609270949"/>
    <Float64 name="a_free_1L_m_s2" valueReference="46" causality="input" variability="continuous" description="free contact-point acceleration (all contact forces zero, minus the flat's second time derivative), held over the step: the track's proxy of the contact point accelerates at a_free - W P" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="profile_accel_1L_m_s2" valueReference="47" causality="input" variability="continuous" description="second time derivative of the vehicle's own flat profile at the contact point (the term a_free subtracts); 0 for a vehicle without a flat model. Only for peak_wheel_accel" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="mobility_1L_1_kg" valueReference="48" causality="input" variability="continuous" description="interface self-mobility W_ii: contact-point acceleration per newton of its own contact force (1/kg); 0 (its start): no mobility data, the proxy ignores the force and peak_wheel_accel is 0" min="0.0" max="1.0" start="0.0"/>
    <Boolean name="wheel_active_1R" valueReference="49" causality="parameter" variability="fixed" description="slot 1R (rail R): false = no wheel, no load, no contact" start="true"/>
    <Float64 name="static_load_1R_n" valueReference="50" causality="parameter" variability="fixed" description="static wheel load the initial state carries" declaredType="Force" min="0.0" max="1000000.0" start="103000.0"/>
    <Float64 name="flat_length_1R_m" valueReference="51" causality="parameter" variability="fixed" description="a flat the track applies to this wheel (0 = none): for a vehicle without a flat model" declaredType="Length" min="0.0" max="0.5" start="0.0"/>
    <Float64 name="flat_depth_1R_m" valueReference="52" causality="parameter" variability="fixed" description="its depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Enumeration name="flat_shape_1R" valueReference="53" causality="parameter" variability="fixed" description="its shape" declaredType="FlatShape" start="1"/>
    <Float64 name="flat_x_1R_m" valueReference="54" causality="parameter" variability="fixed" description="rail position where the flat's centre first touches the rail; it recurs every 2 pi R of travel" declaredType="Length" min="-1000.0" max="1000.0" start="30.0"/>
    <Float64 name="wheel_radius_1R_m" valueReference="55" causality="parameter" variability="fixed" description="wheel radius (for the flats the track applies)" declaredType="Length" min="0.1" max="1.5" start="0.475"/>
    <Float64 name="x_1R_m" valueReference="56" causality="input" variability="continuous" description="wheel position on the rail; until the first doStep it places the wheel (the initial state follows it), after it the track moves the wheel at speed_m_s itself: a set x must agree with that position within 1 mm and is not taken" declaredType="Length" start="36.43"/>
    <Float64 name="z_1R_m" valueReference="57" causality="input" variability="continuous" description="contact-point displacement, down positive, from the point where wheel and undeformed rail just touch (wheel minus its flat profile); at rest: rest_z" declaredType="Length" min="-0.05" max="0.05" start="0.0010726768037548184"/>
    <Float64 name="zdot_1R_m_s" valueReference="58" causality="input" variability="continuous" description="its rate" declaredType="Velocity" min="-50.0" max="50.0" start="0.008647803604793081"/>
    <Float64 name="a_free_1R_m_s2" valueReference="59" causality="input" variability="continuous" description="free contact-point acceleration (all contact forces zero, minus the flat's second time derivative), held over the step: the track's proxy of the contact point accelerates at a_free - W P" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="profile_accel_1R_m_s2" valueReference="60" causality="input" variability="continuous" description="second time derivative of the vehicle's own flat profile at the contact point (the term a_free subtracts); 0 for a vehicle without a flat model. Only for peak_wheel_accel" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="mobility_1R_1_kg" valueReference="61" causality="input" variability="continuous" description="interface self-mobility W_ii: contact-point acceleration per newton of its own contact force (1/kg); 0 (its start): no mobility data, the proxy ignores the force and peak_wheel_accel is 0" min="0.0" max="1.0" start="0.0"/>
    <Boolean name="wheel_active_2L" valueReference="62" causality="parameter" variability="fixed" description="slot 2L (rail L): false = no wheel, no load, no contact" start="true"/>
    <Float64 name="static_load_2L_n" valueReference="63" causality="parameter" variability="fixed" description="static wheel load the initial state carries" declaredType="Force" min="0.0" max="1000000.0" start="103000.0"/>
    <Float64 name="flat_length_2L_m" valueReference="64" causality="parameter" variability="fixed" description="a flat the track applies to this wheel (0 = none): for a vehicle without a flat model" declaredType="Length" min="0.0" max="0.5" start="0.0"/>
    <Float64 name="flat_depth_2L_m" valueReference="65" causality="parameter" variability="fixed" description="its depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Enumeration name="flat_shape_2L" valueReference="66" causality="parameter" variability="fixed" description="its shape" declaredType="FlatShape" start="1"/>
    <Float64 name="flat_x_2L_m" valueReference="67" causality="parameter" variability="fixed" description="rail position where the flat's centre first touches the rail; it recurs every 2 pi R of travel" declaredType="Length" min="-1000.0" max="1000.0" start="30.0"/>
    <Float64 name="wheel_radius_2L_m" valueReference="68" causality="parameter" variability="fixed" description="wheel radius (for the flats the track applies)" declaredType="Length" min="0.1" max="1.5" start="0.475"/>
    <Float64 name="x_2L_m" valueReference="69" causality="input" variability="continuous" description="wheel position on the rail; until the first doStep it places the wheel (the initial state follows it), after it the track moves the wheel at speed_m_s itself: a set x must agree with that position within 1 mm and is not taken" declaredType="Length" start="33.93"/>
    <Float64 name="z_2L_m" valueReference="70" causality="input" variability="continuous" description="contact-point displacement, down positive, from the point where wheel and undeformed rail just touch (wheel minus its flat profile); at rest: rest_z" declaredType="Length" min="-0.05" max="0.05" start="0.0010470131228895445"/>
    <Float64 name="zdot_2L_m_s" valueReference="71" causality="input" variability="continuous" description="its rate" declaredType="Velocity" min="-50.0" max="50.0" start="0.0034188092791415563"/>
    <Float64 name="a_free_2L_m_s2" valueReference="72" causality="input" variability="continuous" description="free contact-point acceleration (all contact forces zero, minus the flat's second time derivative), held over the step: the track's proxy of the contact point accelerates at a_free - W P" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="profile_accel_2L_m_s2" valueReference="73" causality="input" variability="continuous" description="second time derivative of the vehicle's own flat profile at the contact point (the term a_free subtracts); 0 for a vehicle without a flat model. Only for peak_wheel_accel" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="mobility_2L_1_kg" valueReference="74" causality="input" variability="continuous" description="interface self-mobility W_ii: contact-point acceleration per newton of its own contact force (1/kg); 0 (its start): no mobility data, the proxy ignores the force and peak_wheel_accel is 0" min="0.0" max="1.0" start="0.0"/>
    <Boolean name="wheel_active_2R" valueReference="75" causality="parameter" variability="fixed" description="slot 2R (rail R): false = no wheel, no load, no contact" start="true"/>
    <Float64 name="static_load_2R_n" valueReference="76" causality="parameter" variability="fixed" description="static wheel load the initial state carries" declaredType="Force" min="0.0" max="1000000.0" start="103000.0"/>
    <Float64 name="flat_length_2R_m" valueReference="77" causality="parameter" variability="fixed" description="a flat the track applies to this wheel (0 = none): for a vehicle without a flat model" declaredType="Length" min="0.0" max="0.5" start="0.0"/>
    <Float64 name="flat_depth_2R_m" valueReference="78" causality="parameter" variability="fixed" description="its depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Enumeration name="flat_shape_2R" valueReference="79" causality="parameter" variability="fixed" description="its shape" declaredType="FlatShape" start="1"/>
    <Float64 name="flat_x_2R_m" valueReference="80" causality="parameter" variability="fixed" description="rail position where the flat's centre first touches the rail; it recurs every 2 pi R of travel" declaredType="Length" min="-1000.0" max="1000.0" start="30.0"/>
    <Float64 name="wheel_radius_2R_m" valueReference="81" causality="parameter" variability="fixed" description="wheel radius (for the flats the track applies)" declaredType="Length" min="0.1" max="1.5" start="0.475"/>
    <Float64 name="x_2R_m" valueReference="82" causality="input" variability="continuous" description="wheel position on the rail; until the first doStep it places the wheel (the initial state follows it), after it the track moves the wheel at speed_m_s itself: a set x must agree with that position within 1 mm and is not taken" declaredType="Length" start="33.93"/>
    <Float64 name="z_2R_m" valueReference="83" causality="input" variability="continuous" description="contact-point displacement, down positive, from the point where wheel and undeformed rail just touch (wheel minus its flat profile); at rest: rest_z" declaredType="Length" min="-0.05" max="0.05" start="0.001047013122890648"/>
    <Float64 name="zdot_2R_m_s" valueReference="84" causality="input" variability="continuous" description="its rate" declaredType="Velocity" min="-50.0" max="50.0" start="0.0034188092987638965"/>
    <Float64 name="a_free_2R_m_s2" valueReference="85" causality="input" variability="continuous" description="free contact-point acceleration (all contact forces zero, minus the flat's second time derivative), held over the step: the track's proxy of the contact point accelerates at a_free - W P" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="profile_accel_2R_m_s2" valueReference="86" causality="input" variability="continuous" description="second time derivative of the vehicle's own flat profile at the contact point (the term a_free subtracts); 0 for a vehicle without a flat model. Only for peak_wheel_accel" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="mobility_2R_1_kg" valueReference="87" causality="input" variability="continuous" description="interface self-mobility W_ii: contact-point acceleration per newton of its own contact force (1/kg); 0 (its start): no mobility data, the proxy ignores the force and peak_wheel_accel is 0" min="0.0" max="1.0" start="0.0"/>
    <Boolean name="wheel_active_3L" valueReference="88" causality="parameter" variability="fixed" description="slot 3L (rail L): false = no wheel, no load, no contact" start="true"/>
    <Float64 name="static_load_3L_n" valueReference="89" causality="parameter" variability="fixed" description="static wheel load the initial state carries" declaredType="Force" min="0.0" max="1000000.0" start="103000.0"/>
    <Float64 name="flat_length_3L_m" valueReference="90" causality="parameter" variability="fixed" description="a flat the track applies to this wheel (0 = none): for a vehicle without a flat model" declaredType="Length" min="0.0" max="0.5" start="0.0"/>
    <Float64 name="flat_depth_3L_m" valueReference="91" causality="parameter" variability="fixed" description="its depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Enumeration name="flat_shape_3L" valueReference="92" causality="parameter" variability="fixed" description="its shape" declaredType="FlatShape" start="1"/>
    <Float64 name="flat_x_3L_m" valueReference="93" causality="parameter" variability="fixed" description="rail position where the flat's centre first touches the rail; it recurs every 2 pi R of travel" declaredType="Length" min="-1000.0" max="1000.0" start="30.0"/>
    <Float64 name="wheel_radius_3L_m" valueReference="94" causality="parameter" variability="fixed" description="wheel radius (for the flats the track applies)" declaredType="Length" min="0.1" max="1.5" start="0.475"/>
    <Float64 name="x_3L_m" valueReference="95" causality="input" variability="continuous" description="wheel position on the rail; until the first doStep it places the wheel (the initial state follows it), after it the track moves the wheel at speed_m_s itself: a set x must agree with that position within 1 mm and is not taken" declaredType="Length" start="26.07"/>
    <Float64 name="z_3L_m" valueReference="96" causality="input" variability="continuous" description="contact-point displacement, down positive, from the point where wheel and undeformed rail just touch (wheel minus its flat profile); at rest: rest_z" declaredType="Length" min="-0.05" max="0.05" start="0.0010470131228899177"/>
    <Float64 name="zdot_3L_m_s" valueReference="97" causality="input" variability="continuous" description="its rate" declaredType="Velocity" min="-50.0" max="50.0" start="-0.003418809284369201"/>
    <Float64 name="a_free_3L_m_s2" valueReference="98" causality="input" variability="continuous" description="free contact-point acceleration (all contact forces zero, minus the flat's second time derivative), held over the step: the track's proxy of the contact point accelerates at a_free - W P" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="profile_accel_3L_m_s2" valueReference="99" causality="input" variability="continuous" description="second time derivative of the vehicle's own flat profile at the contact point (the term a_free subtracts); 0 for a vehicle without a flat model. Only for peak_wheel_accel" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="mobility_3L_1_kg" valueReference="100" causality="input" variability="continuous" description="interface self-mobility W_ii: contact-point acceleration per newton of its own contact force (1/kg); 0 (its start): no mobility data, the proxy ignores the force and peak_wheel_accel is 0" min="0.0" max="1.0" start="0.0"/>
    <Boolean name="wheel_active_3R" valueReference="101" causality="parameter" variability="fixed" description="slot 3R (rail R): false = no wheel, no load, no contact" start="true"/>
    <Float64 name="static_load_3R_n" valueReference="102" causality="parameter" variability="fixed" description="static wheel load the initial state carries" declaredType="Force" min="0.0" max="1000000.0" start="103000.0"/>
    <Float64 name="flat_length_3R_m" valueReference="103" causality="parameter" variability="fixed" description="a flat the track applies to this wheel (0 = none): for a vehicle without a flat model" declaredType="Length" min="0.0" max="0.5" start="0.0"/>
    <Float64 name="flat_depth_3R_m" valueReference="104" causality="parameter" variability="fixed" description="its depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Enumeration name="flat_shape_3R" valueReference="105" causality="parameter" variability="fixed" description="its shape" declaredType="FlatShape" start="1"/>
    <Float64 name="flat_x_3R_m" valueReference="106" causality="parameter" variability="fixed" description="rail position where the flat's centre first touches the rail; it recurs every 2 pi R of travel" declaredType="Length" min="-1000.0" max="1000.0" start="30.0"/>
    <Float64 name="wheel_radius_3R_m" valueReference="107" causality="parameter" variability="fixed" description="wheel radius (for the flats the track applies)" declaredType="Length" min="0.1" max="1.5" start="0.475"/>
    <Float64 name="x_3R_m" valueReference="108" causality="input" variability="continuous" description="wheel position on the rail; until the first doStep it places the wheel (the initial state follows it), after it the track moves the wheel at speed_m_s itself: a set x must agree with that position within 1 mm and is not taken" declaredType="Length" start="26.07"/>
    <Float64 name="z_3R_m" valueReference="109" causality="input" variability="continuous" description="contact-point displacement, down positive, from the point where wheel and undeformed rail just touch (wheel minus its flat profile); at rest: rest_z" declaredType="Length" min="-0.05" max="0.05" start="0.0010470131228889597"/>
    <Float64 name="zdot_3R_m_s" valueReference="110" causality="input" variability="continuous" description="its rate" declaredType="Velocity" min="-50.0" max="50.0" start="-0.003418809294307059"/>
    <Float64 name="a_free_3R_m_s2" valueReference="111" causality="input" variability="continuous" description="free contact-point acceleration (all contact forces zero, minus the flat's second time derivative), held over the step: the track's proxy of the contact point accelerates at a_free - W P" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="profile_accel_3R_m_s2" valueReference="112" causality="input" variability="continuous" description="second time derivative of the vehicle's own flat profile at the contact point (the term a_free subtracts); 0 for a vehicle without a flat model. Only for peak_wheel_accel" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="mobility_3R_1_kg" valueReference="113" causality="input" variability="continuous" description="interface self-mobility W_ii: contact-point acceleration per newton of its own contact force (1/kg); 0 (its start): no mobility data, the proxy ignores the force and peak_wheel_accel is 0" min="0.0" max="1.0" start="0.0"/>
    <Boolean name="wheel_active_4L" valueReference="114" causality="parameter" variability="fixed" description="slot 4L (rail L): false = no wheel, no load, no contact" start="true"/>
    <Float64 name="static_load_4L_n" valueReference="115" causality="parameter" variability="fixed" description="static wheel load the initial state carries" declaredType="Force" min="0.0" max="1000000.0" start="103000.0"/>
    <Float64 name="flat_length_4L_m" valueReference="116" causality="parameter" variability="fixed" description="a flat the track applies to this wheel (0 = none): for a vehicle without a flat model" declaredType="Length" min="0.0" max="0.5" start="0.0"/>
    <Float64 name="flat_depth_4L_m" valueReference="117" causality="parameter" variability="fixed" description="its depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Enumeration name="flat_shape_4L" valueReference="118" causality="parameter" variability="fixed" description="its shape" declaredType="FlatShape" start="1"/>
    <Float64 name="flat_x_4L_m" valueReference="119" causality="parameter" variability="fixed" description="rail position where the flat's centre first touches the rail; it recurs every 2 pi R of travel" declaredType="Length" min="-1000.0" max="1000.0" start="30.0"/>
    <Float64 name="wheel_radius_4L_m" valueReference="120" causality="parameter" variability="fixed" description="wheel radius (for the flats the track applies)" declaredType="Length" min="0.1" max="1.5" start="0.475"/>
    <Float64 name="x_4L_m" valueReference="121" causality="input" variability="continuous" description="wheel position on the rail; until the first doStep it places the wheel (the initial state follows it), after it the track moves the wheel at speed_m_s itself: a set x must agree with that position within 1 mm and is not taken" declaredType="Length" start="23.57"/>
    <Float64 name="z_4L_m" valueReference="122" causality="input" variability="continuous" description="contact-point displacement, down positive, from the point where wheel and undeformed rail just touch (wheel minus its flat profile); at rest: rest_z" declaredType="Length" min="-0.05" max="0.05" start="0.0010726768037591782"/>
    <Float64 name="zdot_4L_m_s" valueReference="123" causality="input" variability="continuous" description="its rate" declaredType="Velocity" min="-50.0" max="50.0" start="-0.00864780361965482"/>
    <Float64 name="a_free_4L_m_s2" valueReference="124" causality="input" variability="continuous" description="free contact-point acceleration (all contact forces zero, minus the flat's second time derivative), held over the step: the track's proxy of the contact point accelerates at a_free - W P" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="profile_accel_4L_m_s2" valueReference="125" causality="input" variability="continuous" description="second time derivative of the vehicle's own flat profile at the contact point (the term a_free subtracts); 0 for a vehicle without a flat model. Only for peak_wheel_accel" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="mobility_4L_1_kg" valueReference="126" causality="input" variability="continuous" description="interface self-mobility W_ii: contact-point acceleration per newton of its own contact force (1/kg); 0 (its start): no mobility data, the proxy ignores the force and peak_wheel_accel is 0" min="0.0" max="1.0" start="0.0"/>
    <Boolean name="wheel_active_4R" valueReference="127" causality="parameter" variability="fixed" description="slot 4R (rail R): false = no wheel, no load, no contact" start="true"/>
    <Float64 name="static_load_4R_n" valueReference="128" causality="parameter" variability="fixed" description="static wheel load the initial state carries" declaredType="Force" min="0.0" max="1000000.0" start="103000.0"/>
    <Float64 name="flat_length_4R_m" valueReference="129" causality="parameter" variability="fixed" description="a flat the track applies to this wheel (0 = none): for a vehicle without a flat model" declaredType="Length" min="0.0" max="0.5" start="0.0"/>
    <Float64 name="flat_depth_4R_m" valueReference="130" causality="parameter" variability="fixed" description="its depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Enumeration name="flat_shape_4R" valueReference="131" causality="parameter" variability="fixed" description="its shape" declaredType="FlatShape" start="1"/>
    <Float64 name="flat_x_4R_m" valueReference="132" causality="parameter" variability="fixed" description="rail position where the flat's centre first touches the rail; it recurs every 2 pi R of travel" declaredType="Length" min="-1000.0" max="1000.0" start="30.0"/>
    <Float64 name="wheel_radius_4R_m" valueReference="133" causality="parameter" variability="fixed" description="wheel radius (for the flats the track applies)" declaredType="Length" min="0.1" max="1.5" start="0.475"/>
    <Float64 name="x_4R_m" valueReference="134" causality="input" variability="continuous" description="wheel position on the rail; until the first doStep it places the wheel (the initial state follows it), after it the track moves the wheel at speed_m_s itself: a set x must agree with that position within 1 mm and is not taken" declaredType="Length" start="23.57"/>
    <Float64 name="z_4R_m" valueReference="135" causality="input" variability="continuous" description="contact-point displacement, down positive, from the point where wheel and undeformed rail just touch (wheel minus its flat profile); at rest: rest_z" declaredType="Length" min="-0.05" max="0.05" start="0.0010726768037556305"/>
    <Float64 name="zdot_4R_m_s" valueReference="136" causality="input" variability="continuous" description="its rate" declaredType="Velocity" min="-50.0" max="50.0" start="-0.008647803623023372"/>
    <Float64 name="a_free_4R_m_s2" valueReference="137" causality="input" variability="continuous" description="free contact-point acceleration (all contact forces zero, minus the flat's second time derivative), held over the step: the track's proxy of the contact point accelerates at a_free - W P" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="profile_accel_4R_m_s2" valueReference="138" causality="input" variability="continuous" description="second time derivative of the vehicle's own flat profile at the contact point (the term a_free subtracts); 0 for a vehicle without a flat model. Only for peak_wheel_accel" declaredType="Acceleration" min="-100000000.0" max="100000000.0" start="0.0"/>
    <Float64 name="mobility_4R_1_kg" valueReference="139" causality="input" variability="continuous" description="interface self-mobility W_ii: contact-point acceleration per newton of its own contact force (1/kg); 0 (its start): no mobility data, the proxy ignores the force and peak_wheel_accel is 0" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="mobility_cross_1_1_kg" valueReference="140" causality="input" variability="continuous" description="interface cross-mobility W_LR of the two wheels of axle k (kL, kR) (1/kg); W_LR^2 &lt;= W_LL W_RR (checked at doStep)" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="mobility_cross_2_1_kg" valueReference="141" causality="input" variability="continuous" description="interface cross-mobility W_LR of the two wheels of axle k (kL, kR) (1/kg); W_LR^2 &lt;= W_LL W_RR (checked at doStep)" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="mobility_cross_3_1_kg" valueReference="142" causality="input" variability="continuous" description="interface cross-mobility W_LR of the two wheels of axle k (kL, kR) (1/kg); W_LR^2 &lt;= W_LL W_RR (checked at doStep)" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="mobility_cross_4_1_kg" valueReference="143" causality="input" variability="continuous" description="interface cross-mobility W_LR of the two wheels of axle k (kL, kR) (1/kg); W_LR^2 &lt;= W_LL W_RR (checked at doStep)" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="contact_force_1L_n" valueReference="144" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h); in Initialization Mode the force the current inputs give" declaredType="Force"/>
    <Float64 name="peak_contact_force_1L_n" valueReference="145" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="peak_wheel_accel_1L_m_s2" valueReference="146" causality="output" variability="continuous" description="largest |wheel contact-point acceleration| at the internal steps of the last step, rebuilt from the mobility inputs: a_free + profile_accel (extrapolated over the step) - W P; 0 without mobility inputs" declaredType="Acceleration"/>
    <Float64 name="rail_deflection_1L_m" valueReference="147" causality="output" variability="continuous" description="rail deflection under the wheel, down positive" declaredType="Length"/>
    <Float64 name="rest_z_1L_m" valueReference="148" causality="output" variability="continuous" description="the z this wheel must send at rest: rail deflection under its static load plus the Hertz overlap (static_load / C_H)^(2/3); valid in Initialization Mode" declaredType="Length"/>
    <Float64 name="rest_zdot_1L_m_s" valueReference="149" causality="output" variability="continuous" description="the zdot of the quasi-static rolling state (the rate of the rail deflection under the moving wheel)" declaredType="Velocity"/>
    <Float64 name="contact_force_1R_n" valueReference="150" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h); in Initialization Mode the force the current inputs give" declaredType="Force"/>
    <Float64 name="peak_contact_force_1R_n" valueReference="151" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="peak_wheel_accel_1R_m_s2" valueReference="152" causality="output" variability="continuous" description="largest |wheel contact-point acceleration| at the internal steps of the last step, rebuilt from the mobility inputs: a_free + profile_accel (extrapolated over the step) - W P; 0 without mobility inputs" declaredType="Acceleration"/>
    <Float64 name="rail_deflection_1R_m" valueReference="153" causality="output" variability="continuous" description="rail deflection under the wheel, down positive" declaredType="Length"/>
    <Float64 name="rest_z_1R_m" valueReference="154" causality="output" variability="continuous" description="the z this wheel must send at rest: rail deflection under its static load plus the Hertz overlap (static_load / C_H)^(2/3); valid in Initialization Mode" declaredType="Length"/>
    <Float64 name="rest_zdot_1R_m_s" valueReference="155" causality="output" variability="continuous" description="the zdot of the quasi-static rolling state (the rate of the rail deflection under the moving wheel)" declaredType="Velocity"/>
    <Float64 name="contact_force_2L_n" valueReference="156" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h); in Initialization Mode the force the current inputs give" declaredType="Force"/>
    <Float64 name="peak_contact_force_2L_n" valueReference="157" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="peak_wheel_accel_2L_m_s2" valueReference="158" causality="output" variability="continuous" description="largest |wheel contact-point acceleration| at the internal steps of the last step, rebuilt from the mobility inputs: a_free + profile_accel (extrapolated over the step) - W P; 0 without mobility inputs" declaredType="Acceleration"/>
    <Float64 name="rail_deflection_2L_m" valueReference="159" causality="output" variability="continuous" description="rail deflection under the wheel, down positive" declaredType="Length"/>
    <Float64 name="rest_z_2L_m" valueReference="160" causality="output" variability="continuous" description="the z this wheel must send at rest: rail deflection under its static load plus the Hertz overlap (static_load / C_H)^(2/3); valid in Initialization Mode" declaredType="Length"/>
    <Float64 name="rest_zdot_2L_m_s" valueReference="161" causality="output" variability="continuous" description="the zdot of the quasi-static rolling state (the rate of the rail deflection under the moving wheel)" declaredType="Velocity"/>
    <Float64 name="contact_force_2R_n" valueReference="162" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h); in Initialization Mode the force the current inputs give" declaredType="Force"/>
    <Float64 name="peak_contact_force_2R_n" valueReference="163" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="peak_wheel_accel_2R_m_s2" valueReference="164" causality="output" variability="continuous" description="largest |wheel contact-point acceleration| at the internal steps of the last step, rebuilt from the mobility inputs: a_free + profile_accel (extrapolated over the step) - W P; 0 without mobility inputs" declaredType="Acceleration"/>
    <Float64 name="rail_deflection_2R_m" valueReference="165" causality="output" variability="continuous" description="rail deflection under the wheel, down positive" declaredType="Length"/>
    <Float64 name="rest_z_2R_m" valueReference="166" causality="output" variability="continuous" description="the z this wheel must send at rest: rail deflection under its static load plus the Hertz overlap (static_load / C_H)^(2/3); valid in Initialization Mode" declaredType="Length"/>
    <Float64 name="rest_zdot_2R_m_s" valueReference="167" causality="output" variability="continuous" description="the zdot of the quasi-static rolling state (the rate of the rail deflection under the moving wheel)" declaredType="Velocity"/>
    <Float64 name="contact_force_3L_n" valueReference="168" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h); in Initialization Mode the force the current inputs give" declaredType="Force"/>
    <Float64 name="peak_contact_force_3L_n" valueReference="169" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="peak_wheel_accel_3L_m_s2" valueReference="170" causality="output" variability="continuous" description="largest |wheel contact-point acceleration| at the internal steps of the last step, rebuilt from the mobility inputs: a_free + profile_accel (extrapolated over the step) - W P; 0 without mobility inputs" declaredType="Acceleration"/>
    <Float64 name="rail_deflection_3L_m" valueReference="171" causality="output" variability="continuous" description="rail deflection under the wheel, down positive" declaredType="Length"/>
    <Float64 name="rest_z_3L_m" valueReference="172" causality="output" variability="continuous" description="the z this wheel must send at rest: rail deflection under its static load plus the Hertz overlap (static_load / C_H)^(2/3); valid in Initialization Mode" declaredType="Length"/>
    <Float64 name="rest_zdot_3L_m_s" valueReference="173" causality="output" variability="continuous" description="the zdot of the quasi-static rolling state (the rate of the rail deflection under the moving wheel)" declaredType="Velocity"/>
    <Float64 name="contact_force_3R_n" valueReference="174" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h); in Initialization Mode the force the current inputs give" declaredType="Force"/>
    <Float64 name="peak_contact_force_3R_n" valueReference="175" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="peak_wheel_accel_3R_m_s2" valueReference="176" causality="output" variability="continuous" description="largest |wheel contact-point acceleration| at the internal steps of the last step, rebuilt from the mobility inputs: a_free + profile_accel (extrapolated over the step) - W P; 0 without mobility inputs" declaredType="Acceleration"/>
    <Float64 name="rail_deflection_3R_m" valueReference="177" causality="output" variability="continuous" description="rail deflection under the wheel, down positive" declaredType="Length"/>
    <Float64 name="rest_z_3R_m" valueReference="178" causality="output" variability="continuous" description="the z this wheel must send at rest: rail deflection under its static load plus the Hertz overlap (static_load / C_H)^(2/3); valid in Initialization Mode" declaredType="Length"/>
    <Float64 name="rest_zdot_3R_m_s" valueReference="179" causality="output" variability="continuous" description="the zdot of the quasi-static rolling state (the rate of the rail deflection under the moving wheel)" declaredType="Velocity"/>
    <Float64 name="contact_force_4L_n" valueReference="180" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h); in Initialization Mode the force the current inputs give" declaredType="Force"/>
    <Float64 name="peak_contact_force_4L_n" valueReference="181" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="peak_wheel_accel_4L_m_s2" valueReference="182" causality="output" variability="continuous" description="largest |wheel contact-point acceleration| at the internal steps of the last step, rebuilt from the mobility inputs: a_free + profile_accel (extrapolated over the step) - W P; 0 without mobility inputs" declaredType="Acceleration"/>
    <Float64 name="rail_deflection_4L_m" valueReference="183" causality="output" variability="continuous" description="rail deflection under the wheel, down positive" declaredType="Length"/>
    <Float64 name="rest_z_4L_m" valueReference="184" causality="output" variability="continuous" description="the z this wheel must send at rest: rail deflection under its static load plus the Hertz overlap (static_load / C_H)^(2/3); valid in Initialization Mode" declaredType="Length"/>
    <Float64 name="rest_zdot_4L_m_s" valueReference="185" causality="output" variability="continuous" description="the zdot of the quasi-static rolling state (the rate of the rail deflection under the moving wheel)" declaredType="Velocity"/>
    <Float64 name="contact_force_4R_n" valueReference="186" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h); in Initialization Mode the force the current inputs give" declaredType="Force"/>
    <Float64 name="peak_contact_force_4R_n" valueReference="187" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="peak_wheel_accel_4R_m_s2" valueReference="188" causality="output" variability="continuous" description="largest |wheel contact-point acceleration| at the internal steps of the last step, rebuilt from the mobility inputs: a_free + profile_accel (extrapolated over the step) - W P; 0 without mobility inputs" declaredType="Acceleration"/>
    <Float64 name="rail_deflection_4R_m" valueReference="189" causality="output" variability="continuous" description="rail deflection under the wheel, down positive" declaredType="Length"/>
    <Float64 name="rest_z_4R_m" valueReference="190" causality="output" variability="continuous" description="the z this wheel must send at rest: rail deflection under its static load plus the Hertz overlap (static_load / C_H)^(2/3); valid in Initialization Mode" declaredType="Length"/>
    <Float64 name="rest_zdot_4R_m_s" valueReference="191" causality="output" variability="continuous" description="the zdot of the quasi-static rolling state (the rate of the rail deflection under the moving wheel)" declaredType="Velocity"/>
    <Float64 name="rail_accel_obs_L_m_s2" valueReference="192" causality="output" variability="continuous" description="left rail acceleration at observe_x_m" declaredType="Acceleration"/>
    <Float64 name="rail_accel_obs_R_m_s2" valueReference="193" causality="output" variability="continuous" description="right rail acceleration at observe_x_m" declaredType="Acceleration"/>
    <Float64 name="pad_force_obs_L_n" valueReference="194" causality="output" variability="continuous" description="left railpad force at observe_sleeper" declaredType="Force"/>
    <Float64 name="ballast_force_obs_L_n" valueReference="195" causality="output" variability="continuous" description="left ballast force at observe_sleeper" declaredType="Force"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="144"/>
    <Output valueReference="145"/>
    <Output valueReference="146"/>
    <Output valueReference="147"/>
    <Output valueReference="148"/>
    <Output valueReference="149"/>
    <Output valueReference="150"/>
    <Output valueReference="151"/>
    <Output valueReference="152"/>
    <Output valueReference="153"/>
    <Output valueReference="154"/>
    <Output valueReference="155"/>
    <Output valueReference="156"/>
    <Output valueReference="157"/>
    <Output valueReference="158"/>
    <Output valueReference="159"/>
    <Output valueReference="160"/>
    <Output valueReference="161"/>
    <Output valueReference="162"/>
    <Output valueReference="163"/>
    <Output valueReference="164"/>
    <Output valueReference="165"/>
    <Output valueReference="166"/>
    <Output valueReference="167"/>
    <Output valueReference="168"/>
    <Output valueReference="169"/>
    <Output valueReference="170"/>
    <Output valueReference="171"/>
    <Output valueReference="172"/>
    <Output valueReference="173"/>
    <Output valueReference="174"/>
    <Output valueReference="175"/>
    <Output valueReference="176"/>
    <Output valueReference="177"/>
    <Output valueReference="178"/>
    <Output valueReference="179"/>
    <Output valueReference="180"/>
    <Output valueReference="181"/>
    <Output valueReference="182"/>
    <Output valueReference="183"/>
    <Output valueReference="184"/>
    <Output valueReference="185"/>
    <Output valueReference="186"/>
    <Output valueReference="187"/>
    <Output valueReference="188"/>
    <Output valueReference="189"/>
    <Output valueReference="190"/>
    <Output valueReference="191"/>
    <Output valueReference="192"/>
    <Output valueReference="193"/>
    <Output valueReference="194"/>
    <Output valueReference="195"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
    <InitialUnknown valueReference="163"/>
    <InitialUnknown valueReference="164"/>
    <InitialUnknown valueReference="165"/>
    <InitialUnknown valueReference="166"/>
    <InitialUnknown valueReference="167"/>
    <InitialUnknown valueReference="168"/>
    <InitialUnknown valueReference="169"/>
    <InitialUnknown valueReference="170"/>
    <InitialUnknown valueReference="171"/>
    <InitialUnknown valueReference="172"/>
    <InitialUnknown valueReference="173"/>
    <InitialUnknown valueReference="174"/>
    <InitialUnknown valueReference="175"/>
    <InitialUnknown valueReference="176"/>
    <InitialUnknown valueReference="177"/>
    <InitialUnknown valueReference="178"/>
    <InitialUnknown valueReference="179"/>
    <InitialUnknown valueReference="180"/>
    <InitialUnknown valueReference="181"/>
    <InitialUnknown valueReference="182"/>
    <InitialUnknown valueReference="183"/>
    <InitialUnknown valueReference="184"/>
    <InitialUnknown valueReference="185"/>
    <InitialUnknown valueReference="186"/>
    <InitialUnknown valueReference="187"/>
    <InitialUnknown valueReference="188"/>
    <InitialUnknown valueReference="189"/>
    <InitialUnknown valueReference="190"/>
    <InitialUnknown valueReference="191"/>
    <InitialUnknown valueReference="192"/>
    <InitialUnknown valueReference="193"/>
    <InitialUnknown valueReference="194"/>
    <InitialUnknown valueReference="195"/>
  </ModelStructure>
</fmiModelDescription>
