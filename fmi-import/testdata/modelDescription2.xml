<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator" guid="{8c4e810f-3df3-4a00-8276-176fa3c8a0e0}" description="Mass-spring-damper step response (fmi-import test FMU)" generationTool="fmi-import testdata" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="oscillator" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m.s"><BaseUnit m="1" s="1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Position"><Real quantity="Length" unit="m" displayUnit="mm"/></SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real unit="s"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="spring rate per unit mass"><Real start="4" min="0.5" max="20" unit="N/m"/></ScalarVariable>
    <ScalarVariable name="c" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="damping per unit mass"><Real start="0.8" min="0.05" max="10" unit="N.s/m"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="3" causality="output" variability="continuous" initial="exact"><Real declaredType="Position" start="0"/></ScalarVariable>
    <ScalarVariable name="v" valueReference="4" causality="output" variability="continuous" initial="exact"><Real start="0" unit="m/s"/></ScalarVariable>
    <ScalarVariable name="peak" valueReference="5" causality="output" variability="continuous" initial="exact" description="largest x so far"><Real declaredType="Position" start="0"/></ScalarVariable>
    <ScalarVariable name="iae" valueReference="6" causality="output" variability="continuous" initial="exact" description="integral of |x - u|"><Real start="0" unit="m.s"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="7" causality="input" variability="continuous"><Real declaredType="Position" start="1"/></ScalarVariable>
    <ScalarVariable name="n_sub" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="RK4 substeps per communication step"><Integer start="10" min="1" max="1000"/></ScalarVariable>
    <ScalarVariable name="damped" valueReference="9" causality="parameter" variability="fixed" initial="exact"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="label" valueReference="10" causality="parameter" variability="fixed" initial="exact"><String start="osc"/></ScalarVariable>
    <ScalarVariable name="terminate_at" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="the model ends itself here (0: never)"><Real start="0" min="0" unit="s"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
