<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RailVehicle" instantiationToken="{0b6f8a3e-2c1d-4e5f-9a7b-3c4d5e6f7a82}" description="17-DOF freight car with any number of wheel flats (thesis 3.2, 3.4); couples to RailTrack through the contact-point displacement, its free acceleration and mobility, and the contact force. Contract: documentation/INTERFACE.md" generationTool="railfmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="RailVehicle" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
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
    <Unit name="rad">
      <BaseUnit/>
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
    <Float64Type name="Angle" unit="rad"/>
    <Float64Type name="Stiffness" unit="N/m"/>
    <Float64Type name="Inertia" unit="kg.m2"/>
    <Float64Type name="Damping" unit="N.s/m"/>
    <Float64Type name="Pressure" unit="Pa"/>
    <Float64Type name="MassPerLength" unit="kg/m"/>
    <Float64Type name="Area" unit="m2"/>
    <Float64Type name="SecondMomentOfArea" unit="m4"/>
    <Float64Type name="Wavenumber" unit="1/m"/>
    <Float64Type name="CubicStiffness" unit="N/m3"/>
    <EnumerationType name="VehiclePreset" description="vehicle table the unset vehicle parameters follow">
      <Item name="freight" value="1" description="the loaded freight car of Tables 3.1 / 4.2"/>
      <Item name="sun_dhanasekar" value="2" description="the Sun-Dhanasekar vehicle of Table 4.1"/>
    </EnumerationType>
    <EnumerationType name="FlatWheel" description="the wheel a flat slot is on">
      <Item name="none" value="0" description="slot unused"/>
      <Item name="w1L" value="1" description="wheel 1L"/>
      <Item name="w1R" value="2" description="wheel 1R"/>
      <Item name="w2L" value="3" description="wheel 2L"/>
      <Item name="w2R" value="4" description="wheel 2R"/>
      <Item name="w3L" value="5" description="wheel 3L"/>
      <Item name="w3R" value="6" description="wheel 3R"/>
      <Item name="w4L" value="7" description="wheel 4L"/>
      <Item name="w4R" value="8" description="wheel 4R"/>
    </EnumerationType>
    <EnumerationType name="FlatShape" description="wheel-flat geometry">
      <Item name="haversine" value="1" description="eq. 3.50: r = D/2 (1 - cos 2 pi x / L)"/>
      <Item name="chord" value="2" description="a fresh flat: the chord of length L"/>
    </EnumerationType>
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
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="initialization, steps refused, FMU states (debug logging)"/>
    <Category name="logStatusError" description="errors: the message names the function and the variable"/>
    <Category name="logStatusFatal" description="internal errors (a contained panic)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.02" stepSize="0.0001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="simulation time" declaredType="Time"/>
    <Enumeration name="vehicle_preset" valueReference="1" causality="parameter" variability="fixed" description="vehicle table the unset vehicle parameters follow" declaredType="VehiclePreset" start="1"/>
    <Float64 name="car_mass_kg" valueReference="2" causality="parameter" variability="fixed" description="car body mass M_c (kg)" declaredType="Mass" min="100.0" max="1000000.0" start="76150.0"/>
    <Float64 name="bogie_mass_kg" valueReference="3" causality="parameter" variability="fixed" description="bogie frame mass M_b (kg)" declaredType="Mass" min="10.0" max="100000.0" start="1700.0"/>
    <Float64 name="wheelset_mass_kg" valueReference="4" causality="parameter" variability="fixed" description="wheelset mass M_w (kg)" declaredType="Mass" min="10.0" max="100000.0" start="1120.0"/>
    <Float64 name="car_roll_inertia_kg_m2" valueReference="5" causality="parameter" variability="fixed" description="car body roll inertia J_cx (kg.m2)" declaredType="Inertia" min="0.1" max="100000000.0" start="95576.0"/>
    <Float64 name="car_pitch_inertia_kg_m2" valueReference="6" causality="parameter" variability="fixed" description="car body pitch inertia J_cy (kg.m2)" declaredType="Inertia" min="0.1" max="100000000.0" start="726462.0"/>
    <Float64 name="bogie_roll_inertia_kg_m2" valueReference="7" causality="parameter" variability="fixed" description="bogie roll inertia J_bx (kg.m2)" declaredType="Inertia" min="0.1" max="10000000.0" start="1600.0"/>
    <Float64 name="bogie_pitch_inertia_kg_m2" valueReference="8" causality="parameter" variability="fixed" description="bogie pitch inertia J_by (kg.m2)" declaredType="Inertia" min="0.1" max="10000000.0" start="760.0"/>
    <Float64 name="wheelset_roll_inertia_kg_m2" valueReference="9" causality="parameter" variability="fixed" description="wheelset roll inertia J_wx (kg.m2)" declaredType="Inertia" min="0.1" max="1000000.0" start="420.1"/>
    <Float64 name="primary_stiffness_n_m" valueReference="10" causality="parameter" variability="fixed" description="primary suspension stiffness K_p per spring (N/m)" declaredType="Stiffness" min="1000.0" max="100000000000.0" start="788000000.0"/>
    <Float64 name="primary_damping_n_s_m" valueReference="11" causality="parameter" variability="fixed" description="primary suspension damping C_p per damper (N.s/m)" declaredType="Damping" min="0.0" max="100000000.0" start="3500.0"/>
    <Float64 name="secondary_stiffness_n_m" valueReference="12" causality="parameter" variability="fixed" description="secondary suspension stiffness K_s per spring (N/m)" declaredType="Stiffness" min="1000.0" max="100000000000.0" start="5320000.0"/>
    <Float64 name="secondary_damping_n_s_m" valueReference="13" causality="parameter" variability="fixed" description="secondary suspension damping C_s per damper (N.s/m)" declaredType="Damping" min="0.0" max="100000000.0" start="70000.0"/>
    <Float64 name="half_bogie_spacing_m" valueReference="14" causality="parameter" variability="fixed" description="half distance between bogie centres l_c (m)" declaredType="Length" min="0.5" max="50.0" start="5.18"/>
    <Float64 name="half_wheelbase_m" valueReference="15" causality="parameter" variability="fixed" description="half wheelbase of a bogie l_b (m)" declaredType="Length" min="0.2" max="10.0" start="1.25"/>
    <Float64 name="half_secondary_gauge_m" valueReference="16" causality="parameter" variability="fixed" description="half lateral spacing of the secondary springs l_s (m)" declaredType="Length" min="0.1" max="2.0" start="0.8"/>
    <Float64 name="half_primary_gauge_m" valueReference="17" causality="parameter" variability="fixed" description="half lateral spacing of the primary springs l_p, the contact arm (eq. 3.62) (m)" declaredType="Length" min="0.1" max="2.0" start="0.8"/>
    <Float64 name="wheel_radius_m" valueReference="18" causality="parameter" variability="fixed" description="nominal wheel radius R (m)" declaredType="Length" min="0.1" max="2.0" start="0.475"/>
    <Float64 name="speed_m_s" valueReference="19" causality="parameter" variability="fixed" description="constant forward speed" declaredType="Velocity" min="0.01" max="150.0" start="27.77777777777778"/>
    <Float64 name="static_wheel_load_n" valueReference="20" causality="parameter" variability="fixed" description="static wheel load; gravity on the vehicle masses is scaled to produce it" declaredType="Force" min="1.0" max="1000000.0" start="103000.0"/>
    <Float64 name="impact_position_m" valueReference="21" causality="parameter" variability="fixed" description="rail position of the first flat's wheel at its phase-0 strike" declaredType="Length" min="0.01" max="1000.0" start="30.0"/>
    <Float64 name="lead_in_m" valueReference="22" causality="parameter" variability="fixed" description="distance that wheel rolls from t = 0 to that strike" declaredType="Length" min="0.01" max="1000.0" start="1.0"/>
    <Enumeration name="flat1_wheel" valueReference="23" causality="parameter" variability="fixed" description="flat slot 1: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="1"/>
    <Float64 name="flat1_length_m" valueReference="24" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat1_depth_m" valueReference="25" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.00035"/>
    <Float64 name="flat1_phase_rad" valueReference="26" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat1_shape" valueReference="27" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat2_wheel" valueReference="28" causality="parameter" variability="fixed" description="flat slot 2: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat2_length_m" valueReference="29" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat2_depth_m" valueReference="30" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat2_phase_rad" valueReference="31" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat2_shape" valueReference="32" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat3_wheel" valueReference="33" causality="parameter" variability="fixed" description="flat slot 3: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat3_length_m" valueReference="34" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat3_depth_m" valueReference="35" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat3_phase_rad" valueReference="36" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat3_shape" valueReference="37" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat4_wheel" valueReference="38" causality="parameter" variability="fixed" description="flat slot 4: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat4_length_m" valueReference="39" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat4_depth_m" valueReference="40" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat4_phase_rad" valueReference="41" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat4_shape" valueReference="42" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat5_wheel" valueReference="43" causality="parameter" variability="fixed" description="flat slot 5: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat5_length_m" valueReference="44" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat5_depth_m" valueReference="45" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat5_phase_rad" valueReference="46" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat5_shape" valueReference="47" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat6_wheel" valueReference="48" causality="parameter" variability="fixed" description="flat slot 6: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat6_length_m" valueReference="49" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat6_depth_m" valueReference="50" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat6_phase_rad" valueReference="51" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat6_shape" valueReference="52" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat7_wheel" valueReference="53" causality="parameter" variability="fixed" description="flat slot 7: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat7_length_m" valueReference="54" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat7_depth_m" valueReference="55" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat7_phase_rad" valueReference="56" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat7_shape" valueReference="57" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat8_wheel" valueReference="58" causality="parameter" variability="fixed" description="flat slot 8: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat8_length_m" valueReference="59" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat8_depth_m" valueReference="60" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat8_phase_rad" valueReference="61" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat8_shape" valueReference="62" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat9_wheel" valueReference="63" causality="parameter" variability="fixed" description="flat slot 9: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat9_length_m" valueReference="64" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat9_depth_m" valueReference="65" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat9_phase_rad" valueReference="66" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat9_shape" valueReference="67" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat10_wheel" valueReference="68" causality="parameter" variability="fixed" description="flat slot 10: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat10_length_m" valueReference="69" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat10_depth_m" valueReference="70" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat10_phase_rad" valueReference="71" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat10_shape" valueReference="72" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat11_wheel" valueReference="73" causality="parameter" variability="fixed" description="flat slot 11: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat11_length_m" valueReference="74" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat11_depth_m" valueReference="75" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat11_phase_rad" valueReference="76" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat11_shape" valueReference="77" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat12_wheel" valueReference="78" causality="parameter" variability="fixed" description="flat slot 12: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat12_length_m" valueReference="79" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat12_depth_m" valueReference="80" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat12_phase_rad" valueReference="81" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat12_shape" valueReference="82" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat13_wheel" valueReference="83" causality="parameter" variability="fixed" description="flat slot 13: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat13_length_m" valueReference="84" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat13_depth_m" valueReference="85" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat13_phase_rad" valueReference="86" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat13_shape" valueReference="87" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat14_wheel" valueReference="88" causality="parameter" variability="fixed" description="flat slot 14: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat14_length_m" valueReference="89" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat14_depth_m" valueReference="90" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat14_phase_rad" valueReference="91" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat14_shape" valueReference="92" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat15_wheel" valueReference="93" causality="parameter" variability="fixed" description="flat slot 15: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat15_length_m" valueReference="94" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat15_depth_m" valueReference="95" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat15_phase_rad" valueReference="96" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat15_shape" valueReference="97" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="flat16_wheel" valueReference="98" causality="parameter" variability="fixed" description="flat slot 16: its wheel (none = unused); any number of flats per wheel, 16 in all" declaredType="FlatWheel" start="0"/>
    <Float64 name="flat16_length_m" valueReference="99" causality="parameter" variability="fixed" description="flat length" declaredType="Length" min="0.0001" max="0.5" start="0.05"/>
    <Float64 name="flat16_depth_m" valueReference="100" causality="parameter" variability="fixed" description="flat depth; 0 = the shape's own: haversine L^2/16R (eq. 3.51), chord R - sqrt(R^2 - L^2/4) (a chord flat takes only 0)" declaredType="Length" min="0.0" max="0.05" start="0.0"/>
    <Float64 name="flat16_phase_rad" valueReference="101" causality="parameter" variability="fixed" description="phase angle: the flat strikes R phase / v after phase 0 (eq. 3.52-3.53)" declaredType="Angle" min="-100.0" max="100.0" start="0.0"/>
    <Enumeration name="flat16_shape" valueReference="102" causality="parameter" variability="fixed" description="flat shape" declaredType="FlatShape" start="1"/>
    <Enumeration name="settings" valueReference="103" causality="parameter" variability="fixed" description="numerical settings of the track the rest state stands on (give RailTrack the same) (modes, internal step, rotary cut-off, shear modulus) unless modes / internal_step_s / track_rail_shear_modulus_pa are set" declaredType="Settings" start="2"/>
    <Enumeration name="track_preset" valueReference="104" causality="parameter" variability="fixed" description="track table of the track the rest state stands on (give RailTrack the same): the unset track_* parameters follow it" declaredType="TrackPreset" start="1"/>
    <Float64 name="track_rail_mass_kg_m" valueReference="105" causality="parameter" variability="fixed" description="rail mass per unit length m_r (kg/m)" declaredType="MassPerLength" min="1.0" max="500.0" start="60.64"/>
    <Float64 name="track_rail_youngs_modulus_pa" valueReference="106" causality="parameter" variability="fixed" description="rail Young's modulus E (Pa)" declaredType="Pressure" min="1000000000.0" max="1000000000000.0" start="207000000000.0"/>
    <Float64 name="track_rail_second_moment_m4" valueReference="107" causality="parameter" variability="fixed" description="rail second moment of area I (m4)" declaredType="SecondMomentOfArea" min="1e-7" max="0.01" start="2.94e-5"/>
    <Float64 name="track_rail_area_m2" valueReference="108" causality="parameter" variability="fixed" description="rail cross-section area A (m2)" declaredType="Area" min="0.0001" max="0.1" start="0.00777"/>
    <Float64 name="track_rail_shear_modulus_pa" valueReference="109" causality="parameter" variability="fixed" description="rail shear modulus G (printed 8.1e9; steel 8.1e10) (Pa)" declaredType="Pressure" min="100000000.0" max="1000000000000.0" start="81000000000.0"/>
    <Float64 name="track_rail_shear_coefficient" valueReference="110" causality="parameter" variability="fixed" description="Timoshenko shear coefficient kappa (-)" min="0.01" max="1.0" start="0.34"/>
    <Float64 name="track_foundation_shear_n" valueReference="111" causality="parameter" variability="fixed" description="Pasternak shear-layer parameter k_1 under each rail (N)" declaredType="Force" min="0.0" max="1000000000.0" start="666870.0"/>
    <Float64 name="track_sleeper_mass_kg" valueReference="112" causality="parameter" variability="fixed" description="sleeper mass M_s (kg)" declaredType="Mass" min="1.0" max="5000.0" start="250.0"/>
    <Float64 name="track_sleeper_roll_inertia_kg_m2" valueReference="113" causality="parameter" variability="fixed" description="sleeper roll inertia J_s (kg.m2)" declaredType="Inertia" min="0.1" max="10000.0" start="90.0"/>
    <Float64 name="track_pad_stiffness_n_m" valueReference="114" causality="parameter" variability="fixed" description="linear railpad stiffness (N/m)" declaredType="Stiffness" min="100000.0" max="100000000000.0" start="140000000.0"/>
    <Float64 name="track_pad_damping_n_s_m" valueReference="115" causality="parameter" variability="fixed" description="linear railpad damping (N.s/m)" declaredType="Damping" min="0.0" max="100000000.0" start="45000.0"/>
    <Float64 name="track_ballast_stiffness_n_m" valueReference="116" causality="parameter" variability="fixed" description="linear ballast stiffness per rail seat (N/m)" declaredType="Stiffness" min="100000.0" max="100000000000.0" start="40000000.0"/>
    <Float64 name="track_ballast_damping_n_s_m" valueReference="117" causality="parameter" variability="fixed" description="linear ballast damping per rail seat (N.s/m)" declaredType="Damping" min="0.0" max="100000000.0" start="50000.0"/>
    <Float64 name="track_pad_k0_n_m" valueReference="118" causality="parameter" variability="fixed" description="unloaded railpad stiffness k_0 (eq. 3.40) (N/m)" declaredType="Stiffness" min="100000.0" max="100000000000.0" start="115200000.0"/>
    <Float64 name="track_pad_exponent_1_m" valueReference="119" causality="parameter" variability="fixed" description="railpad stiffening exponent b (eq. 3.40) (1/m)" declaredType="Wavenumber" min="0.0" max="1000000.0" start="7490.0"/>
    <Float64 name="track_pad_loss_factor" valueReference="120" causality="parameter" variability="fixed" description="railpad loss factor eta_1 (eq. 3.41) (-)" min="0.0" max="10.0" start="0.25"/>
    <Float64 name="track_ballast_k0_n_m" valueReference="121" causality="parameter" variability="fixed" description="ballast stiffness constant term (eq. 3.43) (N/m)" declaredType="Stiffness" min="100000.0" max="100000000000.0" start="22750000.0"/>
    <Float64 name="track_ballast_k2_n_m3" valueReference="122" causality="parameter" variability="fixed" description="ballast stiffness quadratic coefficient (eq. 3.43) (N/m3)" declaredType="CubicStiffness" min="0.0" max="1e20" start="260000000000000.0"/>
    <Float64 name="track_ballast_loss_factor" valueReference="123" causality="parameter" variability="fixed" description="ballast loss factor eta_2 (eq. 3.44) (-)" min="0.0" max="10.0" start="1.0"/>
    <Float64 name="track_length_m" valueReference="124" causality="parameter" variability="fixed" description="rail length L between the simple supports (m)" declaredType="Length" min="1.0" max="1000.0" start="60.0"/>
    <Int32 name="track_sleepers" valueReference="125" causality="parameter" variability="fixed" description="number of sleepers N (1)" min="1" max="2000" start="100"/>
    <Float64 name="track_sleeper_spacing_m" valueReference="126" causality="parameter" variability="fixed" description="sleeper spacing (m)" declaredType="Length" min="0.1" max="5.0" start="0.6"/>
    <Float64 name="track_first_sleeper_m" valueReference="127" causality="parameter" variability="fixed" description="position of the first sleeper (m)" declaredType="Length" min="0.001" max="100.0" start="0.3"/>
    <Float64 name="track_half_pad_gauge_m" valueReference="128" causality="parameter" variability="fixed" description="half distance between the left and right railpads L_s (m)" declaredType="Length" min="0.1" max="2.0" start="0.8"/>
    <Enumeration name="pad_law" valueReference="129" causality="parameter" variability="fixed" description="railpad law of the track the rest state stands on (give RailTrack the same)" declaredType="SupportLaw" start="2"/>
    <Enumeration name="ballast_law" valueReference="130" causality="parameter" variability="fixed" description="ballast law of the track the rest state stands on (give RailTrack the same)" declaredType="SupportLaw" start="2"/>
    <Enumeration name="force_law" valueReference="131" causality="parameter" variability="fixed" description="force of the nonlinear laws" declaredType="ForceLaw" start="1"/>
    <Int32 name="modes" valueReference="132" causality="parameter" variability="fixed" description="deflection modes per rail of the track the rest state stands on (give RailTrack the same); 0 = from settings (with the static correction, at least one per sleeper)" min="0" max="20000" start="0"/>
    <Float64 name="internal_step_s" valueReference="133" causality="parameter" variability="fixed" description="largest internal RK4 step; 0 = from settings. A communication step h is cut into ceil(h/dt) steps (at most 200000); an unstable step is refused at exitInitializationMode with the largest stable one" declaredType="Time" min="0.0" max="0.001" start="0.0"/>
    <Float64 name="hertz_constant_n_m1_5" valueReference="134" causality="parameter" variability="fixed" description="Hertz constant C_H of P = C_H d^1.5 (eq. 3.47) (N/m^1.5)" min="100000000.0" max="10000000000000.0" start="87000000000.0"/>
    <Float64 name="contact_force_1L_n" valueReference="135" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average); start: the default rest load" declaredType="Force" start="102999.99999445191"/>
    <Float64 name="contact_force_1R_n" valueReference="136" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average); start: the default rest load" declaredType="Force" start="102999.9999880755"/>
    <Float64 name="contact_force_2L_n" valueReference="137" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average); start: the default rest load" declaredType="Force" start="102999.99999854942"/>
    <Float64 name="contact_force_2R_n" valueReference="138" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average); start: the default rest load" declaredType="Force" start="102999.99999405551"/>
    <Float64 name="contact_force_3L_n" valueReference="139" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average); start: the default rest load" declaredType="Force" start="102999.99999845655"/>
    <Float64 name="contact_force_3R_n" valueReference="140" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average); start: the default rest load" declaredType="Force" start="103000.00000069417"/>
    <Float64 name="contact_force_4L_n" valueReference="141" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average); start: the default rest load" declaredType="Force" start="102999.99999794475"/>
    <Float64 name="contact_force_4R_n" valueReference="142" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average); start: the default rest load" declaredType="Force" start="102999.99999864155"/>
    <Float64 name="x_1L_m" valueReference="143" causality="output" variability="continuous" description="contact-point position along the rail" declaredType="Length"/>
    <Float64 name="z_1L_m" valueReference="144" causality="output" variability="continuous" description="contact-point displacement (wheel minus flat profile), down positive, from the point where wheel and undeformed rail just touch" declaredType="Length"/>
    <Float64 name="zdot_1L_m_s" valueReference="145" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_1L_m_s2" valueReference="146" causality="output" variability="continuous" description="axle-box (= contact point, V7) vertical acceleration under the applied force, down positive" declaredType="Acceleration"/>
    <Float64 name="a_free_1L_m_s2" valueReference="147" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free)" declaredType="Acceleration"/>
    <Float64 name="profile_accel_1L_m_s2" valueReference="148" causality="output" variability="continuous" description="second time derivative of the flat profile at the contact point (the term a_free subtracts; RailTrack's profile_accel)" declaredType="Acceleration"/>
    <Float64 name="mobility_1L_1_kg" valueReference="149" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility)"/>
    <Float64 name="x_1R_m" valueReference="150" causality="output" variability="continuous" description="contact-point position along the rail" declaredType="Length"/>
    <Float64 name="z_1R_m" valueReference="151" causality="output" variability="continuous" description="contact-point displacement (wheel minus flat profile), down positive, from the point where wheel and undeformed rail just touch" declaredType="Length"/>
    <Float64 name="zdot_1R_m_s" valueReference="152" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_1R_m_s2" valueReference="153" causality="output" variability="continuous" description="axle-box (= contact point, V7) vertical acceleration under the applied force, down positive" declaredType="Acceleration"/>
    <Float64 name="a_free_1R_m_s2" valueReference="154" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free)" declaredType="Acceleration"/>
    <Float64 name="profile_accel_1R_m_s2" valueReference="155" causality="output" variability="continuous" description="second time derivative of the flat profile at the contact point (the term a_free subtracts; RailTrack's profile_accel)" declaredType="Acceleration"/>
    <Float64 name="mobility_1R_1_kg" valueReference="156" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility)"/>
    <Float64 name="x_2L_m" valueReference="157" causality="output" variability="continuous" description="contact-point position along the rail" declaredType="Length"/>
    <Float64 name="z_2L_m" valueReference="158" causality="output" variability="continuous" description="contact-point displacement (wheel minus flat profile), down positive, from the point where wheel and undeformed rail just touch" declaredType="Length"/>
    <Float64 name="zdot_2L_m_s" valueReference="159" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_2L_m_s2" valueReference="160" causality="output" variability="continuous" description="axle-box (= contact point, V7) vertical acceleration under the applied force, down positive" declaredType="Acceleration"/>
    <Float64 name="a_free_2L_m_s2" valueReference="161" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free)" declaredType="Acceleration"/>
    <Float64 name="profile_accel_2L_m_s2" valueReference="162" causality="output" variability="continuous" description="second time derivative of the flat profile at the contact point (the term a_free subtracts; RailTrack's profile_accel)" declaredType="Acceleration"/>
    <Float64 name="mobility_2L_1_kg" valueReference="163" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility)"/>
    <Float64 name="x_2R_m" valueReference="164" causality="output" variability="continuous" description="contact-point position along the rail" declaredType="Length"/>
    <Float64 name="z_2R_m" valueReference="165" causality="output" variability="continuous" description="contact-point displacement (wheel minus flat profile), down positive, from the point where wheel and undeformed rail just touch" declaredType="Length"/>
    <Float64 name="zdot_2R_m_s" valueReference="166" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_2R_m_s2" valueReference="167" causality="output" variability="continuous" description="axle-box (= contact point, V7) vertical acceleration under the applied force, down positive" declaredType="Acceleration"/>
    <Float64 name="a_free_2R_m_s2" valueReference="168" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free)" declaredType="Acceleration"/>
    <Float64 name="profile_accel_2R_m_s2" valueReference="169" causality="output" variability="continuous" description="second time derivative of the flat profile at the contact point (the term a_free subtracts; RailTrack's profile_accel)" declaredType="Acceleration"/>
    <Float64 name="mobility_2R_1_kg" valueReference="170" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility)"/>
    <Float64 name="x_3L_m" valueReference="171" causality="output" variability="continuous" description="contact-point position along the rail" declaredType="Length"/>
    <Float64 name="z_3L_m" valueReference="172" causality="output" variability="continuous" description="contact-point displacement (wheel minus flat profile), down positive, from the point where wheel and undeformed rail just touch" declaredType="Length"/>
    <Float64 name="zdot_3L_m_s" valueReference="173" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_3L_m_s2" valueReference="174" causality="output" variability="continuous" description="axle-box (= contact point, V7) vertical acceleration under the applied force, down positive" declaredType="Acceleration"/>
    <Float64 name="a_free_3L_m_s2" valueReference="175" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free)" declaredType="Acceleration"/>
    <Float64 name="profile_accel_3L_m_s2" valueReference="176" causality="output" variability="continuous" description="second time derivative of the flat profile at the contact point (the term a_free subtracts; RailTrack's profile_accel)" declaredType="Acceleration"/>
    <Float64 name="mobility_3L_1_kg" valueReference="177" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility)"/>
    <Float64 name="x_3R_m" valueReference="178" causality="output" variability="continuous" description="contact-point position along the rail" declaredType="Length"/>
    <Float64 name="z_3R_m" valueReference="179" causality="output" variability="continuous" description="contact-point displacement (wheel minus flat profile), down positive, from the point where wheel and undeformed rail just touch" declaredType="Length"/>
    <Float64 name="zdot_3R_m_s" valueReference="180" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_3R_m_s2" valueReference="181" causality="output" variability="continuous" description="axle-box (= contact point, V7) vertical acceleration under the applied force, down positive" declaredType="Acceleration"/>
    <Float64 name="a_free_3R_m_s2" valueReference="182" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free)" declaredType="Acceleration"/>
    <Float64 name="profile_accel_3R_m_s2" valueReference="183" causality="output" variability="continuous" description="second time derivative of the flat profile at the contact point (the term a_free subtracts; RailTrack's profile_accel)" declaredType="Acceleration"/>
    <Float64 name="mobility_3R_1_kg" valueReference="184" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility)"/>
    <Float64 name="x_4L_m" valueReference="185" causality="output" variability="continuous" description="contact-point position along the rail" declaredType="Length"/>
    <Float64 name="z_4L_m" valueReference="186" causality="output" variability="continuous" description="contact-point displacement (wheel minus flat profile), down positive, from the point where wheel and undeformed rail just touch" declaredType="Length"/>
    <Float64 name="zdot_4L_m_s" valueReference="187" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_4L_m_s2" valueReference="188" causality="output" variability="continuous" description="axle-box (= contact point, V7) vertical acceleration under the applied force, down positive" declaredType="Acceleration"/>
    <Float64 name="a_free_4L_m_s2" valueReference="189" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free)" declaredType="Acceleration"/>
    <Float64 name="profile_accel_4L_m_s2" valueReference="190" causality="output" variability="continuous" description="second time derivative of the flat profile at the contact point (the term a_free subtracts; RailTrack's profile_accel)" declaredType="Acceleration"/>
    <Float64 name="mobility_4L_1_kg" valueReference="191" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility)"/>
    <Float64 name="x_4R_m" valueReference="192" causality="output" variability="continuous" description="contact-point position along the rail" declaredType="Length"/>
    <Float64 name="z_4R_m" valueReference="193" causality="output" variability="continuous" description="contact-point displacement (wheel minus flat profile), down positive, from the point where wheel and undeformed rail just touch" declaredType="Length"/>
    <Float64 name="zdot_4R_m_s" valueReference="194" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_4R_m_s2" valueReference="195" causality="output" variability="continuous" description="axle-box (= contact point, V7) vertical acceleration under the applied force, down positive" declaredType="Acceleration"/>
    <Float64 name="a_free_4R_m_s2" valueReference="196" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free)" declaredType="Acceleration"/>
    <Float64 name="profile_accel_4R_m_s2" valueReference="197" causality="output" variability="continuous" description="second time derivative of the flat profile at the contact point (the term a_free subtracts; RailTrack's profile_accel)" declaredType="Acceleration"/>
    <Float64 name="mobility_4R_1_kg" valueReference="198" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility)"/>
    <Float64 name="rest_contact_force_1L_n" valueReference="199" causality="output" variability="continuous" description="contact force of the rest state: RailTrack's static_load for this wheel" declaredType="Force"/>
    <Float64 name="rest_contact_force_1R_n" valueReference="200" causality="output" variability="continuous" description="contact force of the rest state: RailTrack's static_load for this wheel" declaredType="Force"/>
    <Float64 name="rest_contact_force_2L_n" valueReference="201" causality="output" variability="continuous" description="contact force of the rest state: RailTrack's static_load for this wheel" declaredType="Force"/>
    <Float64 name="rest_contact_force_2R_n" valueReference="202" causality="output" variability="continuous" description="contact force of the rest state: RailTrack's static_load for this wheel" declaredType="Force"/>
    <Float64 name="rest_contact_force_3L_n" valueReference="203" causality="output" variability="continuous" description="contact force of the rest state: RailTrack's static_load for this wheel" declaredType="Force"/>
    <Float64 name="rest_contact_force_3R_n" valueReference="204" causality="output" variability="continuous" description="contact force of the rest state: RailTrack's static_load for this wheel" declaredType="Force"/>
    <Float64 name="rest_contact_force_4L_n" valueReference="205" causality="output" variability="continuous" description="contact force of the rest state: RailTrack's static_load for this wheel" declaredType="Force"/>
    <Float64 name="rest_contact_force_4R_n" valueReference="206" causality="output" variability="continuous" description="contact force of the rest state: RailTrack's static_load for this wheel" declaredType="Force"/>
    <Float64 name="mobility_cross_1_1_kg" valueReference="207" causality="output" variability="continuous" description="interface cross-mobility of the axle's two wheels W_LR = 1/m_w - l_p^2/J_w (1/kg)"/>
    <Float64 name="mobility_cross_2_1_kg" valueReference="208" causality="output" variability="continuous" description="interface cross-mobility of the axle's two wheels W_LR = 1/m_w - l_p^2/J_w (1/kg)"/>
    <Float64 name="mobility_cross_3_1_kg" valueReference="209" causality="output" variability="continuous" description="interface cross-mobility of the axle's two wheels W_LR = 1/m_w - l_p^2/J_w (1/kg)"/>
    <Float64 name="mobility_cross_4_1_kg" valueReference="210" causality="output" variability="continuous" description="interface cross-mobility of the axle's two wheels W_LR = 1/m_w - l_p^2/J_w (1/kg)"/>
    <Float64 name="car_bounce_m" valueReference="211" causality="output" variability="continuous" description="body motion" declaredType="Length"/>
    <Float64 name="car_pitch_rad" valueReference="212" causality="output" variability="continuous" description="body motion" declaredType="Angle"/>
    <Float64 name="car_roll_rad" valueReference="213" causality="output" variability="continuous" description="body motion" declaredType="Angle"/>
    <Float64 name="bogie1_bounce_m" valueReference="214" causality="output" variability="continuous" description="body motion" declaredType="Length"/>
    <Float64 name="bogie2_bounce_m" valueReference="215" causality="output" variability="continuous" description="body motion" declaredType="Length"/>
    <Float64 name="bogie1_pitch_rad" valueReference="216" causality="output" variability="continuous" description="body motion" declaredType="Angle"/>
    <Float64 name="bogie2_pitch_rad" valueReference="217" causality="output" variability="continuous" description="body motion" declaredType="Angle"/>
    <Float64 name="bogie1_roll_rad" valueReference="218" causality="output" variability="continuous" description="body motion" declaredType="Angle"/>
    <Float64 name="bogie2_roll_rad" valueReference="219" causality="output" variability="continuous" description="body motion" declaredType="Angle"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="143"/>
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
    <Output valueReference="196"/>
    <Output valueReference="197"/>
    <Output valueReference="198"/>
    <Output valueReference="199"/>
    <Output valueReference="200"/>
    <Output valueReference="201"/>
    <Output valueReference="202"/>
    <Output valueReference="203"/>
    <Output valueReference="204"/>
    <Output valueReference="205"/>
    <Output valueReference="206"/>
    <Output valueReference="207"/>
    <Output valueReference="208"/>
    <Output valueReference="209"/>
    <Output valueReference="210"/>
    <Output valueReference="211"/>
    <Output valueReference="212"/>
    <Output valueReference="213"/>
    <Output valueReference="214"/>
    <Output valueReference="215"/>
    <Output valueReference="216"/>
    <Output valueReference="217"/>
    <Output valueReference="218"/>
    <Output valueReference="219"/>
    <InitialUnknown valueReference="143"/>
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
    <InitialUnknown valueReference="196"/>
    <InitialUnknown valueReference="197"/>
    <InitialUnknown valueReference="198"/>
    <InitialUnknown valueReference="199"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="218"/>
    <InitialUnknown valueReference="219"/>
  </ModelStructure>
</fmiModelDescription>
