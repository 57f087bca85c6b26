<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="MemsAccelerometer" instantiationToken="{6c1f0a52-3b7e-4d8a-9a41-7d2b5c0e1f01}" description="Capacitive MEMS accelerometer of the smart wheelset (thesis ch. 7), dynamic model" generationTool="railfmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="MemsAccelerometer" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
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
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="F">
      <BaseUnit kg="-1" m="-2" s="4" A="2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Time" unit="s"/>
    <Float64Type name="Length" unit="m"/>
    <Float64Type name="Velocity" unit="m/s"/>
    <Float64Type name="Acceleration" unit="m/s2"/>
    <Float64Type name="Voltage" unit="V"/>
    <Float64Type name="Capacitance" unit="F"/>
    <EnumerationType name="EstimateStatus" description="meaning of the flat-length estimate">
      <Item name="no_estimate_yet" value="1" description="no revolution window has closed yet, or the speed is outside the calibrated speeds: the estimate is -1"/>
      <Item name="at_most" value="2" description="below the model at the shortest calibrated length: the flat is at most this length (30 mm)"/>
      <Item name="at_least" value="3" description="above the model at the longest calibrated length: the flat is at least this length (80 mm)"/>
      <Item name="estimate" value="4" description="a length inside the calibrated range"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="initialization, steps refused, FMU states (debug logging)"/>
    <Category name="logStatusError" description="errors: the message names the function and the variable"/>
    <Category name="logStatusFatal" description="internal errors (a contained panic)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.01" stepSize="1e-5"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="simulation time" declaredType="Time"/>
    <Float64 name="supply_v" valueReference="1" causality="parameter" variability="fixed" description="half-bridge bias V_s (eq. 7.11); the sensitivity is proportional to it (eq. 7.17: 1.245 mV/g per volt)" declaredType="Voltage" min="0.1" max="10.0" start="5.0"/>
    <Float64 name="accel_m_s2" valueReference="2" causality="input" variability="continuous" description="axle-box acceleration along the sense axis at the communication point, taken as linear between points; the mechanical stop is at about 803 g" declaredType="Acceleration" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="displacement_m" valueReference="3" causality="output" variability="continuous" description="proof-mass displacement relative to the frame, positive for positive acceleration (one communication step behind the input)" declaredType="Length"/>
    <Float64 name="c1_f" valueReference="4" causality="output" variability="continuous" description="sense capacitance C1 (gap closing)" declaredType="Capacitance"/>
    <Float64 name="c2_f" valueReference="5" causality="output" variability="continuous" description="sense capacitance C2 (gap opening)" declaredType="Capacitance"/>
    <Float64 name="output_v" valueReference="6" causality="output" variability="continuous" description="bridge output (C1 - C2)/(C1 + C2) V_s, clipped to the supply (one communication step behind the input)" declaredType="Voltage"/>
    <Boolean name="on_stop" valueReference="7" causality="output" variability="discrete" description="proof mass on a mechanical stop"/>
    <Float64 name="speed_m_s" valueReference="8" causality="input" variability="continuous" description="vehicle speed, for the revolution window and the indicator (calibrated 5-140 km/h)" declaredType="Velocity" min="0.0" max="100.0" start="0.0"/>
    <Float64 name="wheel_radius_m" valueReference="9" causality="parameter" variability="fixed" description="wheel radius: one revolution is 2 pi R / v" declaredType="Length" min="0.1" max="1.0" start="0.475"/>
    <Boolean name="full_load" valueReference="10" causality="parameter" variability="fixed" description="indicator calibration: full (103 kN) or empty (5 kN) car" start="true"/>
    <Float64 name="removal_limit_mm" valueReference="11" causality="parameter" variability="fixed" description="flat length that raises the alarm, inside the calibrated 30-80 mm (AAR 50.8 mm; Transport Canada 63.5 mm; Swedish 40 mm)" min="30.0" max="80.0" start="50.8"/>
    <Float64 name="peak_accel_g" valueReference="12" causality="output" variability="discrete" description="peak |acceleration| seen by the sensor (g, from the output voltage), the larger of the last two closed one-revolution windows (staggered by half a revolution)"/>
    <Float64 name="flat_length_estimate_mm" valueReference="13" causality="output" variability="discrete" description="flat length from the more accurate indicator for the load (full: velocity change, empty: peak acceleration); what it means is flat_length_estimate_status (-1: no estimate)"/>
    <Boolean name="flat_alarm" valueReference="14" causality="output" variability="discrete" description="the flat is at least removal_limit_mm: an estimate at or above it, or at least the longest calibrated length"/>
    <Enumeration name="flat_length_estimate_status" valueReference="16" causality="output" variability="discrete" description="what flat_length_estimate_mm is: no estimate yet, a bound beyond the calibrated lengths, or an estimate" declaredType="EstimateStatus"/>
    <Float64 name="velocity_change_m_s" valueReference="15" causality="output" variability="discrete" description="peak-to-peak of the integrated sensed acceleration over the same windows as peak_accel_g" declaredType="Velocity"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3"/>
    <Output valueReference="4"/>
    <Output valueReference="5"/>
    <Output valueReference="6"/>
    <Output valueReference="7"/>
    <Output valueReference="12"/>
    <Output valueReference="13"/>
    <Output valueReference="14"/>
    <Output valueReference="16"/>
    <Output valueReference="15"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="15"/>
  </ModelStructure>
</fmiModelDescription>
