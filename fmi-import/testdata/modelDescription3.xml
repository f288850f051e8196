<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Oscillator" instantiationToken="{8c4e810f-3df3-4a00-8276-176fa3c8a0e0}" description="Mass-spring-damper step response (fmi-import test FMU)" generationTool="fmi-import testdata" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="oscillator" canHandleVariableCommunicationStepSize="true" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m.s"><BaseUnit m="1" s="1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Position" quantity="Length" unit="m" displayUnit="mm"/>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="k" valueReference="1" causality="parameter" variability="fixed" description="spring rate per unit mass" start="4" min="0.5" max="20" unit="N/m"/>
    <Float64 name="c" valueReference="2" causality="parameter" variability="fixed" description="damping per unit mass" start="0.8" min="0.05" max="10" unit="N.s/m"/>
    <Float64 name="x" valueReference="3" causality="output" variability="continuous" initial="exact" declaredType="Position" start="0"/>
    <Float64 name="v" valueReference="4" causality="output" variability="continuous" initial="exact" start="0" unit="m/s"/>
    <Float64 name="peak" valueReference="5" causality="output" variability="continuous" initial="exact" description="largest x so far" declaredType="Position" start="0"/>
    <Float64 name="iae" valueReference="6" causality="output" variability="continuous" initial="exact" description="integral of |x - u|" start="0" unit="m.s"/>
    <Float64 name="u" valueReference="7" causality="input" variability="continuous" declaredType="Position" start="1"/>
    <Int32 name="n_sub" valueReference="8" causality="parameter" variability="fixed" description="RK4 substeps per communication step" start="10" min="1" max="1000"/>
    <Boolean name="damped" valueReference="9" causality="parameter" variability="fixed" start="true"/>
    <String name="label" valueReference="10" causality="parameter" variability="fixed"><Start value="osc"/></String>
    <Float64 name="terminate_at" valueReference="11" causality="parameter" variability="fixed" description="the model ends itself here (0: never)" start="0" min="0" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3"/>
    <Output valueReference="4"/>
    <Output valueReference="5"/>
    <Output valueReference="6"/>
  </ModelStructure>
</fmiModelDescription>
