<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RailVehicle" instantiationToken="{0b6f8a3e-2c1d-4e5f-9a7b-3c4d5e6f7a81}" description="17-DOF freight car with wheel flats (thesis 3.2, 3.4); couples to RailTrack through the contact-point displacement and the contact force" generationTool="railfmu 0.1.0" variableNamingConvention="flat">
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
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="initialization, steps refused, FMU states (debug logging)"/>
    <Category name="logStatusError" description="errors: the message names the function and the variable"/>
    <Category name="logStatusFatal" description="internal errors (a contained panic)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.1" stepSize="2e-5"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="simulation time" declaredType="Time"/>
    <Float64 name="speed_m_s" valueReference="1" causality="parameter" variability="fixed" description="constant forward speed" declaredType="Velocity" min="0.0" max="100.0" start="27.77777777777778"/>
    <Float64 name="static_wheel_load_n" valueReference="2" causality="parameter" variability="fixed" description="static wheel load; gravity on the vehicle masses is scaled to it" declaredType="Force" min="0.0" max="1000000.0" start="103000.0"/>
    <Float64 name="modes" valueReference="3" causality="parameter" variability="fixed" description="deflection modes per rail (rounded)" min="1.0" max="4000.0" start="100.0"/>
    <Float64 name="internal_step_s" valueReference="4" causality="parameter" variability="fixed" description="internal RK4 step; a communication step is cut into ceil(h/dt) sub-steps (at most 1e6); an unstable step is refused at initialization" declaredType="Time" min="1e-7" max="0.001" start="4.615e-5"/>
    <Boolean name="sun_dhanasekar_vehicle" valueReference="5" causality="parameter" variability="fixed" description="Table 4.1 vehicle instead of the freight car" start="false"/>
    <Boolean name="track_4_1" valueReference="6" causality="parameter" variability="fixed" description="Table 4.1 track instead of Table 4.3" start="false"/>
    <Boolean name="nonlinear_pad" valueReference="7" causality="parameter" variability="fixed" description="nonlinear railpad law (eq. 3.40-3.41)" start="true"/>
    <Boolean name="nonlinear_ballast" valueReference="8" causality="parameter" variability="fixed" description="nonlinear ballast law (eq. 3.43-3.44)" start="true"/>
    <Float64 name="flat_length_1L_m" valueReference="10" causality="parameter" variability="fixed" description="flat length on this wheel, 0 = none" declaredType="Length" min="0.0" start="0.05"/>
    <Float64 name="flat_depth_1L_m" valueReference="20" causality="parameter" variability="fixed" description="flat depth, 0 = L^2/16R (eq. 3.51)" declaredType="Length" min="0.0" start="0.00035"/>
    <Float64 name="flat_phase_1L_rad" valueReference="30" causality="parameter" variability="fixed" description="flat phase (eq. 3.52-3.53)" declaredType="Angle" start="0.0"/>
    <Float64 name="contact_force_1L_n" valueReference="100" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average)" declaredType="Force" start="103000.0"/>
    <Float64 name="flat_length_1R_m" valueReference="11" causality="parameter" variability="fixed" description="flat length on this wheel, 0 = none" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_depth_1R_m" valueReference="21" causality="parameter" variability="fixed" description="flat depth, 0 = L^2/16R (eq. 3.51)" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_phase_1R_rad" valueReference="31" causality="parameter" variability="fixed" description="flat phase (eq. 3.52-3.53)" declaredType="Angle" start="0.0"/>
    <Float64 name="contact_force_1R_n" valueReference="101" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average)" declaredType="Force" start="103000.0"/>
    <Float64 name="flat_length_2L_m" valueReference="12" causality="parameter" variability="fixed" description="flat length on this wheel, 0 = none" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_depth_2L_m" valueReference="22" causality="parameter" variability="fixed" description="flat depth, 0 = L^2/16R (eq. 3.51)" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_phase_2L_rad" valueReference="32" causality="parameter" variability="fixed" description="flat phase (eq. 3.52-3.53)" declaredType="Angle" start="0.0"/>
    <Float64 name="contact_force_2L_n" valueReference="102" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average)" declaredType="Force" start="103000.0"/>
    <Float64 name="flat_length_2R_m" valueReference="13" causality="parameter" variability="fixed" description="flat length on this wheel, 0 = none" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_depth_2R_m" valueReference="23" causality="parameter" variability="fixed" description="flat depth, 0 = L^2/16R (eq. 3.51)" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_phase_2R_rad" valueReference="33" causality="parameter" variability="fixed" description="flat phase (eq. 3.52-3.53)" declaredType="Angle" start="0.0"/>
    <Float64 name="contact_force_2R_n" valueReference="103" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average)" declaredType="Force" start="103000.0"/>
    <Float64 name="flat_length_3L_m" valueReference="14" causality="parameter" variability="fixed" description="flat length on this wheel, 0 = none" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_depth_3L_m" valueReference="24" causality="parameter" variability="fixed" description="flat depth, 0 = L^2/16R (eq. 3.51)" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_phase_3L_rad" valueReference="34" causality="parameter" variability="fixed" description="flat phase (eq. 3.52-3.53)" declaredType="Angle" start="0.0"/>
    <Float64 name="contact_force_3L_n" valueReference="104" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average)" declaredType="Force" start="103000.0"/>
    <Float64 name="flat_length_3R_m" valueReference="15" causality="parameter" variability="fixed" description="flat length on this wheel, 0 = none" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_depth_3R_m" valueReference="25" causality="parameter" variability="fixed" description="flat depth, 0 = L^2/16R (eq. 3.51)" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_phase_3R_rad" valueReference="35" causality="parameter" variability="fixed" description="flat phase (eq. 3.52-3.53)" declaredType="Angle" start="0.0"/>
    <Float64 name="contact_force_3R_n" valueReference="105" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average)" declaredType="Force" start="103000.0"/>
    <Float64 name="flat_length_4L_m" valueReference="16" causality="parameter" variability="fixed" description="flat length on this wheel, 0 = none" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_depth_4L_m" valueReference="26" causality="parameter" variability="fixed" description="flat depth, 0 = L^2/16R (eq. 3.51)" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_phase_4L_rad" valueReference="36" causality="parameter" variability="fixed" description="flat phase (eq. 3.52-3.53)" declaredType="Angle" start="0.0"/>
    <Float64 name="contact_force_4L_n" valueReference="106" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average)" declaredType="Force" start="103000.0"/>
    <Float64 name="flat_length_4R_m" valueReference="17" causality="parameter" variability="fixed" description="flat length on this wheel, 0 = none" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_depth_4R_m" valueReference="27" causality="parameter" variability="fixed" description="flat depth, 0 = L^2/16R (eq. 3.51)" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="flat_phase_4R_rad" valueReference="37" causality="parameter" variability="fixed" description="flat phase (eq. 3.52-3.53)" declaredType="Angle" start="0.0"/>
    <Float64 name="contact_force_4R_n" valueReference="107" causality="input" variability="continuous" description="wheel-rail contact force, held over the step (RailTrack's step average)" declaredType="Force" start="103000.0"/>
    <Float64 name="x_1L_m" valueReference="200" causality="output" variability="continuous" description="longitudinal position on the rail" declaredType="Length"/>
    <Float64 name="z_1L_m" valueReference="210" causality="output" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile), down positive" declaredType="Length"/>
    <Float64 name="zdot_1L_m_s" valueReference="220" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_1L_m_s2" valueReference="230" causality="output" variability="continuous" description="axle-box vertical acceleration under the applied force" declaredType="Acceleration"/>
    <Float64 name="a_free_1L_m_s2" valueReference="250" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free input)" declaredType="Acceleration"/>
    <Float64 name="mobility_1L_1_kg" valueReference="260" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility input)"/>
    <Float64 name="x_1R_m" valueReference="201" causality="output" variability="continuous" description="longitudinal position on the rail" declaredType="Length"/>
    <Float64 name="z_1R_m" valueReference="211" causality="output" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile), down positive" declaredType="Length"/>
    <Float64 name="zdot_1R_m_s" valueReference="221" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_1R_m_s2" valueReference="231" causality="output" variability="continuous" description="axle-box vertical acceleration under the applied force" declaredType="Acceleration"/>
    <Float64 name="a_free_1R_m_s2" valueReference="251" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free input)" declaredType="Acceleration"/>
    <Float64 name="mobility_1R_1_kg" valueReference="261" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility input)"/>
    <Float64 name="x_2L_m" valueReference="202" causality="output" variability="continuous" description="longitudinal position on the rail" declaredType="Length"/>
    <Float64 name="z_2L_m" valueReference="212" causality="output" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile), down positive" declaredType="Length"/>
    <Float64 name="zdot_2L_m_s" valueReference="222" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_2L_m_s2" valueReference="232" causality="output" variability="continuous" description="axle-box vertical acceleration under the applied force" declaredType="Acceleration"/>
    <Float64 name="a_free_2L_m_s2" valueReference="252" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free input)" declaredType="Acceleration"/>
    <Float64 name="mobility_2L_1_kg" valueReference="262" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility input)"/>
    <Float64 name="x_2R_m" valueReference="203" causality="output" variability="continuous" description="longitudinal position on the rail" declaredType="Length"/>
    <Float64 name="z_2R_m" valueReference="213" causality="output" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile), down positive" declaredType="Length"/>
    <Float64 name="zdot_2R_m_s" valueReference="223" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_2R_m_s2" valueReference="233" causality="output" variability="continuous" description="axle-box vertical acceleration under the applied force" declaredType="Acceleration"/>
    <Float64 name="a_free_2R_m_s2" valueReference="253" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free input)" declaredType="Acceleration"/>
    <Float64 name="mobility_2R_1_kg" valueReference="263" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility input)"/>
    <Float64 name="x_3L_m" valueReference="204" causality="output" variability="continuous" description="longitudinal position on the rail" declaredType="Length"/>
    <Float64 name="z_3L_m" valueReference="214" causality="output" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile), down positive" declaredType="Length"/>
    <Float64 name="zdot_3L_m_s" valueReference="224" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_3L_m_s2" valueReference="234" causality="output" variability="continuous" description="axle-box vertical acceleration under the applied force" declaredType="Acceleration"/>
    <Float64 name="a_free_3L_m_s2" valueReference="254" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free input)" declaredType="Acceleration"/>
    <Float64 name="mobility_3L_1_kg" valueReference="264" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility input)"/>
    <Float64 name="x_3R_m" valueReference="205" causality="output" variability="continuous" description="longitudinal position on the rail" declaredType="Length"/>
    <Float64 name="z_3R_m" valueReference="215" causality="output" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile), down positive" declaredType="Length"/>
    <Float64 name="zdot_3R_m_s" valueReference="225" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_3R_m_s2" valueReference="235" causality="output" variability="continuous" description="axle-box vertical acceleration under the applied force" declaredType="Acceleration"/>
    <Float64 name="a_free_3R_m_s2" valueReference="255" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free input)" declaredType="Acceleration"/>
    <Float64 name="mobility_3R_1_kg" valueReference="265" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility input)"/>
    <Float64 name="x_4L_m" valueReference="206" causality="output" variability="continuous" description="longitudinal position on the rail" declaredType="Length"/>
    <Float64 name="z_4L_m" valueReference="216" causality="output" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile), down positive" declaredType="Length"/>
    <Float64 name="zdot_4L_m_s" valueReference="226" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_4L_m_s2" valueReference="236" causality="output" variability="continuous" description="axle-box vertical acceleration under the applied force" declaredType="Acceleration"/>
    <Float64 name="a_free_4L_m_s2" valueReference="256" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free input)" declaredType="Acceleration"/>
    <Float64 name="mobility_4L_1_kg" valueReference="266" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility input)"/>
    <Float64 name="x_4R_m" valueReference="207" causality="output" variability="continuous" description="longitudinal position on the rail" declaredType="Length"/>
    <Float64 name="z_4R_m" valueReference="217" causality="output" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile), down positive" declaredType="Length"/>
    <Float64 name="zdot_4R_m_s" valueReference="227" causality="output" variability="continuous" description="its rate" declaredType="Velocity"/>
    <Float64 name="axlebox_accel_4R_m_s2" valueReference="237" causality="output" variability="continuous" description="axle-box vertical acceleration under the applied force" declaredType="Acceleration"/>
    <Float64 name="a_free_4R_m_s2" valueReference="257" causality="output" variability="continuous" description="free contact-point acceleration: every contact force zero, minus the flat profile's second time derivative (RailTrack's a_free input)" declaredType="Acceleration"/>
    <Float64 name="mobility_4R_1_kg" valueReference="267" causality="output" variability="continuous" description="interface self-mobility W_ii = 1/m_w + l_p^2/J_w (1/kg; RailTrack's mobility input)"/>
    <Float64 name="mobility_cross_1_1_kg" valueReference="270" causality="output" variability="continuous" description="interface cross-mobility of the axle's two wheels W_LR = 1/m_w - l_p^2/J_w (1/kg)"/>
    <Float64 name="mobility_cross_2_1_kg" valueReference="271" causality="output" variability="continuous" description="interface cross-mobility of the axle's two wheels W_LR = 1/m_w - l_p^2/J_w (1/kg)"/>
    <Float64 name="mobility_cross_3_1_kg" valueReference="272" causality="output" variability="continuous" description="interface cross-mobility of the axle's two wheels W_LR = 1/m_w - l_p^2/J_w (1/kg)"/>
    <Float64 name="mobility_cross_4_1_kg" valueReference="273" causality="output" variability="continuous" description="interface cross-mobility of the axle's two wheels W_LR = 1/m_w - l_p^2/J_w (1/kg)"/>
    <Float64 name="car_bounce_m" valueReference="240" causality="output" variability="continuous" description="body motion" declaredType="Length"/>
    <Float64 name="car_pitch_rad" valueReference="241" causality="output" variability="continuous" description="body motion" declaredType="Angle"/>
    <Float64 name="car_roll_rad" valueReference="242" causality="output" variability="continuous" description="body motion" declaredType="Angle"/>
    <Float64 name="bogie1_bounce_m" valueReference="243" causality="output" variability="continuous" description="body motion" declaredType="Length"/>
    <Float64 name="bogie2_bounce_m" valueReference="244" causality="output" variability="continuous" description="body motion" declaredType="Length"/>
    <Float64 name="bogie1_pitch_rad" valueReference="245" causality="output" variability="continuous" description="body motion" declaredType="Angle"/>
    <Float64 name="bogie2_pitch_rad" valueReference="246" causality="output" variability="continuous" description="body motion" declaredType="Angle"/>
    <Float64 name="bogie1_roll_rad" valueReference="247" causality="output" variability="continuous" description="body motion" declaredType="Angle"/>
    <Float64 name="bogie2_roll_rad" valueReference="248" causality="output" variability="continuous" description="body motion" declaredType="Angle"/>
    <Float64 name="bogie_mass_kg" valueReference="60" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Mass" start="1700.0"/>
    <Float64 name="bogie_pitch_inertia_kg_m2" valueReference="61" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Inertia" start="760.0"/>
    <Float64 name="bogie_roll_inertia_kg_m2" valueReference="62" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Inertia" start="1600.0"/>
    <Float64 name="car_mass_kg" valueReference="63" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Mass" start="76150.0"/>
    <Float64 name="car_pitch_inertia_kg_m2" valueReference="64" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Inertia" start="726462.0"/>
    <Float64 name="car_roll_inertia_kg_m2" valueReference="65" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Inertia" start="95576.0"/>
    <Float64 name="half_bogie_spacing_m" valueReference="66" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Length" start="5.18"/>
    <Float64 name="half_primary_gauge_m" valueReference="67" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Length" start="0.8"/>
    <Float64 name="half_secondary_gauge_m" valueReference="68" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Length" start="0.8"/>
    <Float64 name="half_wheelbase_m" valueReference="69" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Length" start="1.25"/>
    <Float64 name="primary_damping_n_s_m" valueReference="70" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Damping" start="3500.0"/>
    <Float64 name="primary_stiffness_n_m" valueReference="71" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Stiffness" start="788000000.0"/>
    <Float64 name="secondary_damping_n_s_m" valueReference="72" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Damping" start="70000.0"/>
    <Float64 name="secondary_stiffness_n_m" valueReference="73" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Stiffness" start="5320000.0"/>
    <Float64 name="wheel_radius_m" valueReference="74" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Length" start="0.475"/>
    <Float64 name="wheelset_mass_kg" valueReference="75" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Mass" start="1120.0"/>
    <Float64 name="wheelset_roll_inertia_kg_m2" valueReference="76" causality="parameter" variability="fixed" description="vehicle table (start: freight car); unset fields follow sun_dhanasekar_vehicle's preset" declaredType="Inertia" start="420.1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200"/>
    <Output valueReference="210"/>
    <Output valueReference="220"/>
    <Output valueReference="230"/>
    <Output valueReference="250"/>
    <Output valueReference="260"/>
    <Output valueReference="201"/>
    <Output valueReference="211"/>
    <Output valueReference="221"/>
    <Output valueReference="231"/>
    <Output valueReference="251"/>
    <Output valueReference="261"/>
    <Output valueReference="202"/>
    <Output valueReference="212"/>
    <Output valueReference="222"/>
    <Output valueReference="232"/>
    <Output valueReference="252"/>
    <Output valueReference="262"/>
    <Output valueReference="203"/>
    <Output valueReference="213"/>
    <Output valueReference="223"/>
    <Output valueReference="233"/>
    <Output valueReference="253"/>
    <Output valueReference="263"/>
    <Output valueReference="204"/>
    <Output valueReference="214"/>
    <Output valueReference="224"/>
    <Output valueReference="234"/>
    <Output valueReference="254"/>
    <Output valueReference="264"/>
    <Output valueReference="205"/>
    <Output valueReference="215"/>
    <Output valueReference="225"/>
    <Output valueReference="235"/>
    <Output valueReference="255"/>
    <Output valueReference="265"/>
    <Output valueReference="206"/>
    <Output valueReference="216"/>
    <Output valueReference="226"/>
    <Output valueReference="236"/>
    <Output valueReference="256"/>
    <Output valueReference="266"/>
    <Output valueReference="207"/>
    <Output valueReference="217"/>
    <Output valueReference="227"/>
    <Output valueReference="237"/>
    <Output valueReference="257"/>
    <Output valueReference="267"/>
    <Output valueReference="270"/>
    <Output valueReference="271"/>
    <Output valueReference="272"/>
    <Output valueReference="273"/>
    <Output valueReference="240"/>
    <Output valueReference="241"/>
    <Output valueReference="242"/>
    <Output valueReference="243"/>
    <Output valueReference="244"/>
    <Output valueReference="245"/>
    <Output valueReference="246"/>
    <Output valueReference="247"/>
    <Output valueReference="248"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="250"/>
    <InitialUnknown valueReference="260"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="231"/>
    <InitialUnknown valueReference="251"/>
    <InitialUnknown valueReference="261"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="232"/>
    <InitialUnknown valueReference="252"/>
    <InitialUnknown valueReference="262"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="233"/>
    <InitialUnknown valueReference="253"/>
    <InitialUnknown valueReference="263"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="234"/>
    <InitialUnknown valueReference="254"/>
    <InitialUnknown valueReference="264"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="235"/>
    <InitialUnknown valueReference="255"/>
    <InitialUnknown valueReference="265"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="236"/>
    <InitialUnknown valueReference="256"/>
    <InitialUnknown valueReference="266"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="237"/>
    <InitialUnknown valueReference="257"/>
    <InitialUnknown valueReference="267"/>
    <InitialUnknown valueReference="270"/>
    <InitialUnknown valueReference="271"/>
    <InitialUnknown valueReference="272"/>
    <InitialUnknown valueReference="273"/>
    <InitialUnknown valueReference="240"/>
    <InitialUnknown valueReference="241"/>
    <InitialUnknown valueReference="242"/>
    <InitialUnknown valueReference="243"/>
    <InitialUnknown valueReference="244"/>
    <InitialUnknown valueReference="245"/>
    <InitialUnknown valueReference="246"/>
    <InitialUnknown valueReference="247"/>
    <InitialUnknown valueReference="248"/>
  </ModelStructure>
</fmiModelDescription>
