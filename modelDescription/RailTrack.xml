<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RailTrack" instantiationToken="{5d2e7c91-8a4b-4f3e-b6d0-1e2f3a4b5c62}" description="Two Timoshenko rails on discrete pads, sleepers and ballast with nonlinear Hertz contact (thesis 3.3-3.5); inputs per wheel: position, contact-point displacement and velocity; outputs the step-averaged contact force" generationTool="railfmu 0.1.0" variableNamingConvention="flat">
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
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Time" unit="s"/>
    <Float64Type name="Length" unit="m"/>
    <Float64Type name="Velocity" unit="m/s"/>
    <Float64Type name="Acceleration" unit="m/s2"/>
    <Float64Type name="Force" unit="N"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="initialization, steps refused, FMU states (debug logging)"/>
    <Category name="logStatusError" description="errors: the message names the function and the variable"/>
    <Category name="logStatusFatal" description="internal errors (a contained panic)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.1" stepSize="2e-5"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="simulation time" declaredType="Time"/>
    <Float64 name="speed_m_s" valueReference="1" causality="parameter" variability="fixed" description="constant forward speed" declaredType="Velocity" min="0.0" start="27.77777777777778"/>
    <Float64 name="static_wheel_load_n" valueReference="2" causality="parameter" variability="fixed" description="static wheel load; gravity on the vehicle masses is scaled to it" declaredType="Force" min="0.0" start="103000.0"/>
    <Float64 name="modes" valueReference="3" causality="parameter" variability="fixed" description="deflection modes per rail (rounded)" min="1.0" start="100.0"/>
    <Float64 name="internal_step_s" valueReference="4" causality="parameter" variability="fixed" description="internal RK4 step; a communication step is cut into ceil(h/dt) sub-steps" declaredType="Time" min="0.0" start="4.615e-5"/>
    <Boolean name="sun_dhanasekar_vehicle" valueReference="5" causality="parameter" variability="fixed" description="Table 4.1 vehicle instead of the freight car" start="false"/>
    <Boolean name="track_4_1" valueReference="6" causality="parameter" variability="fixed" description="Table 4.1 track instead of Table 4.3" start="false"/>
    <Boolean name="nonlinear_pad" valueReference="7" causality="parameter" variability="fixed" description="nonlinear railpad law (eq. 3.40-3.41)" start="true"/>
    <Boolean name="nonlinear_ballast" valueReference="8" causality="parameter" variability="fixed" description="nonlinear ballast law (eq. 3.43-3.44)" start="true"/>
    <Float64 name="observe_x_m" valueReference="9" causality="parameter" variability="fixed" description="rail position of the observation point" declaredType="Length" min="0.0" start="30.0"/>
    <Float64 name="observe_sleeper" valueReference="50" causality="parameter" variability="fixed" description="observation sleeper (1-based)" min="1.0" start="50.0"/>
    <Boolean name="wheel_active_1L" valueReference="130" causality="parameter" variability="fixed" description="false: this wheel does not exist (no contact)" start="true"/>
    <Float64 name="x_1L_m" valueReference="100" causality="input" variability="continuous" description="wheel position on the rail" declaredType="Length" start="0.0"/>
    <Float64 name="z_1L_m" valueReference="110" causality="input" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile)" declaredType="Length" start="0.0"/>
    <Float64 name="zdot_1L_m_s" valueReference="120" causality="input" variability="continuous" description="its rate, used to extrapolate across the step" declaredType="Velocity" start="0.0"/>
    <Boolean name="wheel_active_1R" valueReference="131" causality="parameter" variability="fixed" description="false: this wheel does not exist (no contact)" start="true"/>
    <Float64 name="x_1R_m" valueReference="101" causality="input" variability="continuous" description="wheel position on the rail" declaredType="Length" start="0.0"/>
    <Float64 name="z_1R_m" valueReference="111" causality="input" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile)" declaredType="Length" start="0.0"/>
    <Float64 name="zdot_1R_m_s" valueReference="121" causality="input" variability="continuous" description="its rate, used to extrapolate across the step" declaredType="Velocity" start="0.0"/>
    <Boolean name="wheel_active_2L" valueReference="132" causality="parameter" variability="fixed" description="false: this wheel does not exist (no contact)" start="true"/>
    <Float64 name="x_2L_m" valueReference="102" causality="input" variability="continuous" description="wheel position on the rail" declaredType="Length" start="0.0"/>
    <Float64 name="z_2L_m" valueReference="112" causality="input" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile)" declaredType="Length" start="0.0"/>
    <Float64 name="zdot_2L_m_s" valueReference="122" causality="input" variability="continuous" description="its rate, used to extrapolate across the step" declaredType="Velocity" start="0.0"/>
    <Boolean name="wheel_active_2R" valueReference="133" causality="parameter" variability="fixed" description="false: this wheel does not exist (no contact)" start="true"/>
    <Float64 name="x_2R_m" valueReference="103" causality="input" variability="continuous" description="wheel position on the rail" declaredType="Length" start="0.0"/>
    <Float64 name="z_2R_m" valueReference="113" causality="input" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile)" declaredType="Length" start="0.0"/>
    <Float64 name="zdot_2R_m_s" valueReference="123" causality="input" variability="continuous" description="its rate, used to extrapolate across the step" declaredType="Velocity" start="0.0"/>
    <Boolean name="wheel_active_3L" valueReference="134" causality="parameter" variability="fixed" description="false: this wheel does not exist (no contact)" start="true"/>
    <Float64 name="x_3L_m" valueReference="104" causality="input" variability="continuous" description="wheel position on the rail" declaredType="Length" start="0.0"/>
    <Float64 name="z_3L_m" valueReference="114" causality="input" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile)" declaredType="Length" start="0.0"/>
    <Float64 name="zdot_3L_m_s" valueReference="124" causality="input" variability="continuous" description="its rate, used to extrapolate across the step" declaredType="Velocity" start="0.0"/>
    <Boolean name="wheel_active_3R" valueReference="135" causality="parameter" variability="fixed" description="false: this wheel does not exist (no contact)" start="true"/>
    <Float64 name="x_3R_m" valueReference="105" causality="input" variability="continuous" description="wheel position on the rail" declaredType="Length" start="0.0"/>
    <Float64 name="z_3R_m" valueReference="115" causality="input" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile)" declaredType="Length" start="0.0"/>
    <Float64 name="zdot_3R_m_s" valueReference="125" causality="input" variability="continuous" description="its rate, used to extrapolate across the step" declaredType="Velocity" start="0.0"/>
    <Boolean name="wheel_active_4L" valueReference="136" causality="parameter" variability="fixed" description="false: this wheel does not exist (no contact)" start="true"/>
    <Float64 name="x_4L_m" valueReference="106" causality="input" variability="continuous" description="wheel position on the rail" declaredType="Length" start="0.0"/>
    <Float64 name="z_4L_m" valueReference="116" causality="input" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile)" declaredType="Length" start="0.0"/>
    <Float64 name="zdot_4L_m_s" valueReference="126" causality="input" variability="continuous" description="its rate, used to extrapolate across the step" declaredType="Velocity" start="0.0"/>
    <Boolean name="wheel_active_4R" valueReference="137" causality="parameter" variability="fixed" description="false: this wheel does not exist (no contact)" start="true"/>
    <Float64 name="x_4R_m" valueReference="107" causality="input" variability="continuous" description="wheel position on the rail" declaredType="Length" start="0.0"/>
    <Float64 name="z_4R_m" valueReference="117" causality="input" variability="continuous" description="contact-point vertical displacement (wheel minus flat profile)" declaredType="Length" start="0.0"/>
    <Float64 name="zdot_4R_m_s" valueReference="127" causality="input" variability="continuous" description="its rate, used to extrapolate across the step" declaredType="Velocity" start="0.0"/>
    <Float64 name="contact_force_1L_n" valueReference="200" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h)" declaredType="Force"/>
    <Float64 name="peak_contact_force_1L_n" valueReference="210" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="rail_deflection_1L_m" valueReference="220" causality="output" variability="continuous" description="rail deflection under the wheel" declaredType="Length"/>
    <Float64 name="contact_force_1R_n" valueReference="201" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h)" declaredType="Force"/>
    <Float64 name="peak_contact_force_1R_n" valueReference="211" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="rail_deflection_1R_m" valueReference="221" causality="output" variability="continuous" description="rail deflection under the wheel" declaredType="Length"/>
    <Float64 name="contact_force_2L_n" valueReference="202" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h)" declaredType="Force"/>
    <Float64 name="peak_contact_force_2L_n" valueReference="212" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="rail_deflection_2L_m" valueReference="222" causality="output" variability="continuous" description="rail deflection under the wheel" declaredType="Length"/>
    <Float64 name="contact_force_2R_n" valueReference="203" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h)" declaredType="Force"/>
    <Float64 name="peak_contact_force_2R_n" valueReference="213" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="rail_deflection_2R_m" valueReference="223" causality="output" variability="continuous" description="rail deflection under the wheel" declaredType="Length"/>
    <Float64 name="contact_force_3L_n" valueReference="204" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h)" declaredType="Force"/>
    <Float64 name="peak_contact_force_3L_n" valueReference="214" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="rail_deflection_3L_m" valueReference="224" causality="output" variability="continuous" description="rail deflection under the wheel" declaredType="Length"/>
    <Float64 name="contact_force_3R_n" valueReference="205" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h)" declaredType="Force"/>
    <Float64 name="peak_contact_force_3R_n" valueReference="215" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="rail_deflection_3R_m" valueReference="225" causality="output" variability="continuous" description="rail deflection under the wheel" declaredType="Length"/>
    <Float64 name="contact_force_4L_n" valueReference="206" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h)" declaredType="Force"/>
    <Float64 name="peak_contact_force_4L_n" valueReference="216" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="rail_deflection_4L_m" valueReference="226" causality="output" variability="continuous" description="rail deflection under the wheel" declaredType="Length"/>
    <Float64 name="contact_force_4R_n" valueReference="207" causality="output" variability="continuous" description="contact force averaged over the last step (impulse / h)" declaredType="Force"/>
    <Float64 name="peak_contact_force_4R_n" valueReference="217" causality="output" variability="continuous" description="largest contact force at the internal steps of the last step" declaredType="Force"/>
    <Float64 name="rail_deflection_4R_m" valueReference="227" causality="output" variability="continuous" description="rail deflection under the wheel" declaredType="Length"/>
    <Float64 name="rail_accel_obs_L_m_s2" valueReference="240" causality="output" variability="continuous" description="observation point / sleeper" declaredType="Acceleration"/>
    <Float64 name="rail_accel_obs_R_m_s2" valueReference="241" causality="output" variability="continuous" description="observation point / sleeper" declaredType="Acceleration"/>
    <Float64 name="pad_force_obs_L_n" valueReference="242" causality="output" variability="continuous" description="observation point / sleeper" declaredType="Force"/>
    <Float64 name="ballast_force_obs_L_n" valueReference="243" causality="output" variability="continuous" description="observation point / sleeper" declaredType="Force"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200"/>
    <Output valueReference="210"/>
    <Output valueReference="220"/>
    <Output valueReference="201"/>
    <Output valueReference="211"/>
    <Output valueReference="221"/>
    <Output valueReference="202"/>
    <Output valueReference="212"/>
    <Output valueReference="222"/>
    <Output valueReference="203"/>
    <Output valueReference="213"/>
    <Output valueReference="223"/>
    <Output valueReference="204"/>
    <Output valueReference="214"/>
    <Output valueReference="224"/>
    <Output valueReference="205"/>
    <Output valueReference="215"/>
    <Output valueReference="225"/>
    <Output valueReference="206"/>
    <Output valueReference="216"/>
    <Output valueReference="226"/>
    <Output valueReference="207"/>
    <Output valueReference="217"/>
    <Output valueReference="227"/>
    <Output valueReference="240"/>
    <Output valueReference="241"/>
    <Output valueReference="242"/>
    <Output valueReference="243"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="240"/>
    <InitialUnknown valueReference="241"/>
    <InitialUnknown valueReference="242"/>
    <InitialUnknown valueReference="243"/>
  </ModelStructure>
</fmiModelDescription>
