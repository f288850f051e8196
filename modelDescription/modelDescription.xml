<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OrcaRallyCar" guid="{e1764751-8d45-5710-82e0-1f12fc4e750f}" description="ORCA FIA T1 off-road rally car: 7-DOF planar half car with gas-charged hysteretic dampers (Maniowski 2014)" author="ORCA optimiser project" version="0.1.0" copyright="ORCA optimiser project" license="MIT" generationTool="orca-rally-car build.rs" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="36">
  <ModelExchange modelIdentifier="OrcaRallyCar" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="OrcaRallyCar" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.1019367991845056"/>
    </Unit>
    <Unit name="m/s1.75">
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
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
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N/m3">
      <BaseUnit kg="1" m="-2" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialisation, resets, snapshots and solver statistics"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard: rejected values, failed steps"/>
    <Category name="logStatusError" description="Calls that return fmi2Error: illegal call sequences, bad arguments"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.6" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="road.profile" valueReference="0" description="Road profile: 0 flat, 1 single 1-cos bump (hopa), 2 1-cos waves (wavy), 3 ISO 8608 random road (road.iso_class, road.seed), 4 measured profile (road.file)" causality="parameter" variability="fixed">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="road.iso_class" valueReference="1" description="ISO 8608 road class of road.profile = 3: 1..8 for A..H (G_d(0.1/m) = 16e-6 * 4^(class-1) m^3)" causality="parameter" variability="fixed">
      <Integer min="1" max="8" start="3"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="road.seed" valueReference="2" description="Seed of the ISO 8608 random road (same seed, same road)" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="road.file" valueReference="1000" description="Measured road profile of road.profile = 4: CSV with header, distance [m] from the front wheel centre at t = 0 and height [m]; relative paths resolve against the FMU's resources folder" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="road.height" valueReference="1" description="Bump height or wave peak-to-valley height" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="0.5" start="0.14"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="road.length" valueReference="2" description="Bump length or wavelength" causality="parameter" variability="fixed">
      <Real unit="m" min="0.5" max="50.0" start="2.5"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="road.start" valueReference="3" description="Start of the obstacle ahead of the front wheel centre at t = 0" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="1000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="vehicle.v0" valueReference="4" description="Initial forward speed" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0.0" max="60.0" start="25.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="vehicle.mass_body" valueReference="5" description="Sprung mass including crew and fuel" causality="parameter" variability="fixed">
      <Real unit="kg" min="100.0" max="10000.0" start="1100.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="vehicle.mass_front" valueReference="6" description="Front unsprung mass (whole axle)" causality="parameter" variability="fixed">
      <Real unit="kg" min="5.0" max="2000.0" start="260.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="vehicle.mass_rear" valueReference="7" description="Rear unsprung mass (whole axle)" causality="parameter" variability="fixed">
      <Real unit="kg" min="5.0" max="2000.0" start="200.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="vehicle.Jy" valueReference="8" description="Body pitch inertia about the CG" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="10.0" max="20000.0" start="860.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="vehicle.Jw_front" valueReference="9" description="Spin inertia of the two front wheels (2 x 2.1)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.05" max="100.0" start="4.2"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="vehicle.Jw_rear" valueReference="10" description="Spin inertia of the two rear wheels (2 x 2.1)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.05" max="100.0" start="4.2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="vehicle.wheelbase" valueReference="11" description="Wheelbase" causality="parameter" variability="fixed">
      <Real unit="m" min="1.0" max="6.0" start="2.75"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="vehicle.l1" valueReference="12" description="Front axle to CG, horizontal" causality="parameter" variability="fixed">
      <Real unit="m" min="0.2" max="5.8" start="1.3"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="vehicle.h0" valueReference="13" description="CG height above the wheel-centre line" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="2.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="vehicle.arm_length" valueReference="14" description="Length of the front leading and rear trailing radius arms" causality="parameter" variability="fixed">
      <Real unit="m" min="0.3" max="3.0" start="0.95"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="vehicle.arm_angle" valueReference="15" description="Arm inclination at design position, positive with the pivot above the axle" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-0.6" max="0.6" start="0.15707963267948966"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="vehicle.g" valueReference="16" description="Gravitational acceleration" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="1.0" max="30.0" start="9.81"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="tyre.R0" valueReference="17" description="Tyre radius" causality="parameter" variability="fixed">
      <Real unit="m" min="0.15" max="0.8" start="0.36"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="tyre.Kt" valueReference="18" description="Radial tyre stiffness per axle (2 x K0)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="10000.0" max="10000000.0" start="480000.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="tyre.Ct" valueReference="19" description="Radial tyre damping per axle" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="100000.0" start="1236.45"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="tyre.mu" valueReference="20" description="Magic Formula peak factor D (friction coefficient)" causality="parameter" variability="fixed">
      <Real min="0.0" max="2.0" start="0.9"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="tyre.B" valueReference="21" description="Magic Formula stiffness factor" causality="parameter" variability="fixed">
      <Real min="0.1" max="50.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="tyre.C" valueReference="22" description="Magic Formula shape factor" causality="parameter" variability="fixed">
      <Real min="0.5" max="3.0" start="1.65"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="tyre.E" valueReference="23" description="Magic Formula curvature factor" causality="parameter" variability="fixed">
      <Real min="-10.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="tyre.v_eps" valueReference="24" description="Floor of the slip denominator" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0.01" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="spring.front.k_main" valueReference="25" description="Front main spring rate (per axle)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="2000000.0" start="80439.7"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="spring.front.k_tender" valueReference="26" description="Front tender spring rate (per axle)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="20000000.0" start="160879.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="spring.rear.k_main" valueReference="27" description="Rear main spring rate (per axle)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="2000000.0" start="86627.4"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="spring.rear.k_tender" valueReference="28" description="Rear tender spring rate (per axle)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000.0" max="20000000.0" start="173255.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="spring.crossover" valueReference="29" description="Stroke at which the tender spring goes solid" causality="parameter" variability="fixed">
      <Real unit="m" min="-0.3" max="0.0" start="-0.05"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="spring.front.preload" valueReference="30" description="Front spring preload at s = 0 (static load minus gas force)" causality="calculatedParameter" variability="fixed">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="spring.rear.preload" valueReference="31" description="Rear spring preload at s = 0 (static load minus gas force)" causality="calculatedParameter" variability="fixed">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="gas.rod_area" valueReference="32" description="Rod area per damper (20 mm rod)" causality="parameter" variability="fixed">
      <Real unit="m2" min="1e-6" max="0.01" start="0.0003141592653589793"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="gas.p0" valueReference="33" description="Absolute gas pressure at s = 0" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" min="100000.0" max="10000000.0" start="1300000.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="gas.volume" valueReference="34" description="Gas volume per damper at s = 0" causality="parameter" variability="fixed">
      <Real unit="m3" min="1e-6" max="0.01" start="0.0002"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="gas.n" valueReference="35" description="Polytropic index" causality="parameter" variability="fixed">
      <Real min="1.0" max="1.67" start="1.3"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="gas.p_atm" valueReference="36" description="Ambient pressure" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" min="0.0" max="200000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="gas.dampers_per_axle" valueReference="3" description="Number of dampers per axle" causality="parameter" variability="fixed">
      <Integer min="1" max="8" start="4"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="damper.front.c_ls_comp" valueReference="37" description="Front low-speed compression slope (set0)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="10.0" max="10000000.0" start="12903.7"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="damper.front.c_hs_comp" valueReference="38" description="Front high-speed compression slope (set0)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="10.0" max="10000000.0" start="1470.41"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="damper.front.c_ls_reb" valueReference="39" description="Front low-speed rebound slope (set0)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="10.0" max="10000000.0" start="83129.8"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="damper.front.c_hs_reb" valueReference="40" description="Front high-speed rebound slope (set0)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="10.0" max="10000000.0" start="5580.2"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="damper.front.d1" valueReference="41" description="Front adjuster d1: low-speed compression multiplier" causality="parameter" variability="fixed">
      <Real min="0.05" max="20.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="damper.front.d2" valueReference="42" description="Front adjuster d2: high-speed compression multiplier" causality="parameter" variability="fixed">
      <Real min="0.05" max="20.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="damper.front.d3" valueReference="43" description="Front adjuster d3: low-speed rebound multiplier" causality="parameter" variability="fixed">
      <Real min="0.05" max="20.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="damper.front.d4" valueReference="44" description="Front adjuster d4: high-speed rebound multiplier" causality="parameter" variability="fixed">
      <Real min="0.05" max="20.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="damper.rear.c_ls_comp" valueReference="45" description="Rear low-speed compression slope (set0)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="10.0" max="10000000.0" start="13066.4"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="damper.rear.c_hs_comp" valueReference="46" description="Rear high-speed compression slope (set0)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="10.0" max="10000000.0" start="4089.66"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="damper.rear.c_ls_reb" valueReference="47" description="Rear low-speed rebound slope (set0)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="10.0" max="10000000.0" start="60016.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="damper.rear.c_hs_reb" valueReference="48" description="Rear high-speed rebound slope (set0)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="10.0" max="10000000.0" start="9975.72"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="damper.rear.d1" valueReference="49" description="Rear adjuster d1: low-speed compression multiplier" causality="parameter" variability="fixed">
      <Real min="0.05" max="20.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="damper.rear.d2" valueReference="50" description="Rear adjuster d2: high-speed compression multiplier" causality="parameter" variability="fixed">
      <Real min="0.05" max="20.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="damper.rear.d3" valueReference="51" description="Rear adjuster d3: low-speed rebound multiplier" causality="parameter" variability="fixed">
      <Real min="0.05" max="20.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="damper.rear.d4" valueReference="52" description="Rear adjuster d4: high-speed rebound multiplier" causality="parameter" variability="fixed">
      <Real min="0.05" max="20.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="damper.v_knee_comp" valueReference="53" description="Compression knee velocity (fixed by the adjusters)" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0.001" max="5.0" start="0.12"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="damper.v_knee_reb" valueReference="54" description="Rebound knee velocity (fixed by the adjusters)" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0.001" max="5.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="damper.front.table" valueReference="1001" description="Measured front damper curve (empty: the parametric backbone): CSV with header, stroke velocity [m/s] and force [N] of the axle's dampers together, rebound positive; relative paths resolve against the FMU's resources folder" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="damper.rear.table" valueReference="1002" description="Measured rear damper curve (empty: the parametric backbone), as damper.front.table" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="damper.k_h" valueReference="55" description="Hysteresis (series) stiffness per axle; 0 switches the damper off" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="3991260.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="damper.hysteresis" valueReference="0" description="Maxwell hysteresis element on; false uses the backbone force directly" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="stop.bump.s" valueReference="56" description="Hydraulic bump stop engagement stroke" causality="parameter" variability="fixed">
      <Real unit="m" min="-0.4" max="0.0" start="-0.13979"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="stop.bump.k" valueReference="57" description="Bump stop linear spring term" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" max="1000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="stop.bump.k3" valueReference="58" description="Bump stop cubic spring term" causality="parameter" variability="fixed">
      <Real unit="N/m3" min="0.0" max="1000000000000.0" start="20000000.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="stop.bump.c" valueReference="59" description="Bump stop damping at full engagement" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="10000000.0" start="5228.27"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="stop.bump.ramp" valueReference="60" description="Engagement depth over which the bump stop damping ramps in" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="0.2" start="0.01"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="stop.metal.s" valueReference="61" description="Metal stop stroke" causality="parameter" variability="fixed">
      <Real unit="m" min="-0.5" max="0.0" start="-0.17"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="stop.metal.k" valueReference="62" description="Metal stop stiffness" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="5000000.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="stop.metal.c" valueReference="63" description="Metal stop damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="stop.rebound.s" valueReference="64" description="Rebound stop stroke" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="0.5" start="0.08"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="stop.rebound.k" valueReference="65" description="Rebound stop stiffness" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="500000.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="stop.rebound.c" valueReference="66" description="Rebound stop damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="5000.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="stop.rebound.ramp" valueReference="67" description="Engagement depth over which the rebound stop damping ramps in" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="0.2" start="0.005"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="seat.x" valueReference="68" description="Driver seat x in the body frame (forward of the CG positive)" causality="parameter" variability="fixed">
      <Real unit="m" min="-4.0" max="4.0" start="-0.654044"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="seat.z" valueReference="69" description="Driver seat z in the body frame" causality="parameter" variability="fixed">
      <Real unit="m" min="-2.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="driver.acc.torque" valueReference="70" description="Drive torque amplitude (total, both axles)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="50000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="driver.acc.t0" valueReference="71" description="Drive torque ramp-up start" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="driver.acc.t1" valueReference="72" description="Drive torque ramp-up end" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="driver.acc.t2" valueReference="73" description="Drive torque ramp-down start" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="driver.acc.t3" valueReference="74" description="Drive torque ramp-down end" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000000.0" start="1.6"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="driver.brake.torque" valueReference="75" description="Brake torque magnitude (total, both axles)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="50000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="driver.brake.t0" valueReference="76" description="Brake torque ramp-up start" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="driver.brake.t1" valueReference="77" description="Brake torque ramp-up end" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="driver.brake.t2" valueReference="78" description="Brake torque ramp-down start" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="driver.brake.t3" valueReference="79" description="Brake torque ramp-down end" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000000.0" start="1.6"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="driver.split_drive" valueReference="80" description="Share of the drive torque on the front axle" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="driver.split_brake" valueReference="81" description="Share of the brake torque on the front axle" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.6"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="driver.torque_front" valueReference="82" description="Extra wheel torque on the front axle, added to the driver functions" causality="input" variability="continuous">
      <Real unit="N.m" min="-50000.0" max="50000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="driver.torque_rear" valueReference="83" description="Extra wheel torque on the rear axle, added to the driver functions" causality="input" variability="continuous">
      <Real unit="N.m" min="-50000.0" max="50000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="solver.rtol" valueReference="84" description="Relative tolerance of the Dormand-Prince integrator" causality="parameter" variability="fixed">
      <Real min="1e-12" max="0.01" start="1e-6"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="solver.atol_position" valueReference="85" description="Absolute tolerance of positions and angles" causality="parameter" variability="fixed">
      <Real min="1e-15" max="1.0" start="1e-6"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="solver.atol_velocity" valueReference="86" description="Absolute tolerance of velocities and rates" causality="parameter" variability="fixed">
      <Real min="1e-15" max="10.0" start="1e-5"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="solver.atol_force" valueReference="87" description="Absolute tolerance of the damper-force states" causality="parameter" variability="fixed">
      <Real unit="N" min="1e-12" max="1000.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="solver.h_max" valueReference="88" description="Largest internal step" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="solver.h_min" valueReference="89" description="Step-size floor; a step below it ends the run with fmi2Discard" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-15" max="0.001" start="1e-10"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="body.x" valueReference="90" description="Body CG forward position" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="body.z" valueReference="91" description="Body CG height" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="body.pitch" valueReference="92" description="Body pitch angle, positive nose down" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="body.vx" valueReference="93" description="Body CG forward speed" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="body.vz" valueReference="94" description="Body CG vertical speed" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="body.pitch_rate" valueReference="95" description="Body pitch rate" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="seat.az" valueReference="96" description="Driver seat vertical acceleration, world vertical, gravity excluded" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="suspension.front.stroke" valueReference="97" description="Front stroke, negative in compression" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="suspension.rear.stroke" valueReference="98" description="Rear stroke, negative in compression" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="suspension.front.velocity" valueReference="99" description="Front stroke velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="suspension.rear.velocity" valueReference="100" description="Rear stroke velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="suspension.front.spring_force" valueReference="101" description="Front main+tender spring force" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="suspension.rear.spring_force" valueReference="102" description="Rear main+tender spring force" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="suspension.front.gas_force" valueReference="103" description="Front damper gas force" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="suspension.rear.gas_force" valueReference="104" description="Rear damper gas force" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="suspension.front.stop_force" valueReference="105" description="Front bump, metal and rebound stop force" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="suspension.rear.stop_force" valueReference="106" description="Rear bump, metal and rebound stop force" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="damper.front.force" valueReference="107" description="Front hydraulic damper force, positive in rebound" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="damper.rear.force" valueReference="108" description="Rear hydraulic damper force, positive in rebound" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="tyre.front.Fz" valueReference="109" description="Front wheel normal load" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="tyre.rear.Fz" valueReference="110" description="Rear wheel normal load" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="tyre.front.Fx" valueReference="111" description="Front longitudinal tyre force" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="tyre.rear.Fx" valueReference="112" description="Rear longitudinal tyre force" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="tyre.front.deflection" valueReference="113" description="Front radial tyre deflection, negative when airborne" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="tyre.rear.deflection" valueReference="114" description="Rear radial tyre deflection, negative when airborne" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="wheel.front.omega" valueReference="115" description="Front wheel spin rate" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="wheel.rear.omega" valueReference="116" description="Rear wheel spin rate" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="wheel.front.torque" valueReference="117" description="Total wheel torque on the front axle (driver functions + input)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="wheel.rear.torque" valueReference="118" description="Total wheel torque on the rear axle (driver functions + input)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="road.front.height" valueReference="119" description="Road height under the front wheel centre" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="road.rear.height" valueReference="120" description="Road height under the rear wheel centre" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="objective.peak_pitch" valueReference="121" description="max |pitch| over the 1 kHz grid from the start time" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="objective.peak_az" valueReference="122" description="max |seat a_z| over the 1 kHz grid" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="objective.std_az" valueReference="123" description="Population std of seat a_z over the 1 kHz grid" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="objective.std_Fz_front" valueReference="124" description="Population std of the front normal load" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="objective.std_Fz_rear" valueReference="125" description="Population std of the rear normal load" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="objective.max_std_Fz" valueReference="126" description="max of the front and rear normal-load std" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="objective.max_compression_front" valueReference="127" description="Largest front compression (-stroke, at least 0) over the 1 kHz grid" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="objective.max_compression_rear" valueReference="128" description="Largest rear compression (-stroke, at least 0) over the 1 kHz grid" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="objective.max_coil_force_front" valueReference="129" description="Largest |front coilover force| (springs, gas, stops and damper) over the 1 kHz grid" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="objective.max_coil_force_rear" valueReference="130" description="Largest |rear coilover force| (springs, gas, stops and damper) over the 1 kHz grid" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="objective.peak_ax" valueReference="131" description="max |seat horizontal acceleration| (world frame) over the 1 kHz grid" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="objective.speed_loss" valueReference="132" description="Loss of forward speed: body vx at the first sample minus its minimum since" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="objective.settling_time" valueReference="133" description="From the last landing (end of a phase with both tyres unloaded) to the last sample with |pitch rate| &gt; 0.1 rad/s; 0 without a landing" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="objective.jump_length" valueReference="134" description="Body x travelled during the longest phase with both tyres unloaded" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="objective.jump_height" valueReference="135" description="Highest body CG height in that flight above its height at the first sample" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="objective.az_wk_rms" valueReference="136" description="ISO 2631-1 frequency-weighted r.m.s. of seat a_z (W_k: band limiting 0.4-100 Hz, a-v transition 12.5 Hz, upward step 2.37/3.35 Hz; bilinear at 1 kHz) over the 1 kHz grid" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="objective.vdv" valueReference="137" description="ISO 2631-1 vibration dose value of the W_k-weighted seat a_z, (sum a_w^4 dt)^(1/4), over the 1 kHz grid" causality="output" variability="continuous">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="seat.accel_x" valueReference="138" description="Driver seat horizontal acceleration, world horizontal, positive forward" causality="output" variability="continuous">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="objective.samples" valueReference="4" description="Number of 1 kHz samples accumulated" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="solver.rhs_evaluations" valueReference="5" description="Right-hand-side evaluations of the integrator so far" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="solver.steps_accepted" valueReference="6" description="Accepted integrator steps so far" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="solver.steps_rejected" valueReference="7" description="Rejected integrator steps so far" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="state.body_x" valueReference="139" description="Continuous state 1 of 16 (Model Exchange): Body CG horizontal position X" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="state.body_z" valueReference="140" description="Continuous state 2 of 16 (Model Exchange): Body CG height Z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="state.body_pitch" valueReference="141" description="Continuous state 3 of 16 (Model Exchange): Body pitch angle phi (nose down positive, as body.pitch)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="state.wheel_front_angle" valueReference="142" description="Continuous state 4 of 16 (Model Exchange): Front wheel rotation angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="state.wheel_rear_angle" valueReference="143" description="Continuous state 5 of 16 (Model Exchange): Rear wheel rotation angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="state.stroke_front" valueReference="144" description="Continuous state 6 of 16 (Model Exchange): Front suspension stroke s_f" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="state.stroke_rear" valueReference="145" description="Continuous state 7 of 16 (Model Exchange): Rear suspension stroke s_r" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="state.body_vx" valueReference="146" description="Continuous state 8 of 16 (Model Exchange): Body CG horizontal velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="state.body_vz" valueReference="147" description="Continuous state 9 of 16 (Model Exchange): Body CG vertical velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="state.body_pitch_rate" valueReference="148" description="Continuous state 10 of 16 (Model Exchange): Body pitch rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="state.wheel_front_spin" valueReference="149" description="Continuous state 11 of 16 (Model Exchange): Front wheel spin rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="state.wheel_rear_spin" valueReference="150" description="Continuous state 12 of 16 (Model Exchange): Rear wheel spin rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="state.stroke_front_rate" valueReference="151" description="Continuous state 13 of 16 (Model Exchange): Front stroke rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="state.stroke_rear_rate" valueReference="152" description="Continuous state 14 of 16 (Model Exchange): Rear stroke rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="state.damper_front_force" valueReference="153" description="Continuous state 15 of 16 (Model Exchange): Front damper force (Maxwell hysteresis state; without hysteresis its derivative is 0)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="state.damper_rear_force" valueReference="154" description="Continuous state 16 of 16 (Model Exchange): Rear damper force (Maxwell hysteresis state; without hysteresis its derivative is 0)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="der(state.body_x)" valueReference="155" description="Time derivative of state.body_x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="152" unit="m/s"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="der(state.body_z)" valueReference="156" description="Time derivative of state.body_z" causality="local" variability="continuous" initial="calculated">
      <Real derivative="153" unit="m/s"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="der(state.body_pitch)" valueReference="157" description="Time derivative of state.body_pitch" causality="local" variability="continuous" initial="calculated">
      <Real derivative="154" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="der(state.wheel_front_angle)" valueReference="158" description="Time derivative of state.wheel_front_angle" causality="local" variability="continuous" initial="calculated">
      <Real derivative="155" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="der(state.wheel_rear_angle)" valueReference="159" description="Time derivative of state.wheel_rear_angle" causality="local" variability="continuous" initial="calculated">
      <Real derivative="156" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="der(state.stroke_front)" valueReference="160" description="Time derivative of state.stroke_front" causality="local" variability="continuous" initial="calculated">
      <Real derivative="157" unit="m/s"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="der(state.stroke_rear)" valueReference="161" description="Time derivative of state.stroke_rear" causality="local" variability="continuous" initial="calculated">
      <Real derivative="158" unit="m/s"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="der(state.body_vx)" valueReference="162" description="Time derivative of state.body_vx" causality="local" variability="continuous" initial="calculated">
      <Real derivative="159" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="der(state.body_vz)" valueReference="163" description="Time derivative of state.body_vz" causality="local" variability="continuous" initial="calculated">
      <Real derivative="160" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="der(state.body_pitch_rate)" valueReference="164" description="Time derivative of state.body_pitch_rate" causality="local" variability="continuous" initial="calculated">
      <Real derivative="161" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="der(state.wheel_front_spin)" valueReference="165" description="Time derivative of state.wheel_front_spin" causality="local" variability="continuous" initial="calculated">
      <Real derivative="162" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="der(state.wheel_rear_spin)" valueReference="166" description="Time derivative of state.wheel_rear_spin" causality="local" variability="continuous" initial="calculated">
      <Real derivative="163" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="der(state.stroke_front_rate)" valueReference="167" description="Time derivative of state.stroke_front_rate" causality="local" variability="continuous" initial="calculated">
      <Real derivative="164" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="der(state.stroke_rear_rate)" valueReference="168" description="Time derivative of state.stroke_rear_rate" causality="local" variability="continuous" initial="calculated">
      <Real derivative="165" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="der(state.damper_front_force)" valueReference="169" description="Time derivative of state.damper_front_force" causality="local" variability="continuous" initial="calculated">
      <Real derivative="166" unit="N/s"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="der(state.damper_rear_force)" valueReference="170" description="Time derivative of state.damper_rear_force" causality="local" variability="continuous" initial="calculated">
      <Real derivative="167" unit="N/s"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="damper.front.clicks" valueReference="1003" description="Click map of the front dampers (empty: none): CSV of dyno curves measured at click settings, columns lsc, hsc, lsr, hsr, velocity [m/s], force [N] of the axle's dampers together, rebound positive, after a range: and a reference: line (docs/own-car.md); the curve at damper.front.lsc..hsr replaces the backbone, as damper.front.table does; relative paths resolve against the FMU's resources folder" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="damper.rear.clicks" valueReference="1004" description="Click map of the rear dampers (empty: none), as damper.front.clicks" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="damper.front.lsc" valueReference="8" description="Front low-speed compression adjuster of damper.front.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed">
      <Integer min="-1" max="1000" start="-1"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="damper.front.hsc" valueReference="9" description="Front high-speed compression adjuster of damper.front.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed">
      <Integer min="-1" max="1000" start="-1"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="damper.front.lsr" valueReference="10" description="Front low-speed rebound adjuster of damper.front.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed">
      <Integer min="-1" max="1000" start="-1"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="damper.front.hsr" valueReference="11" description="Front high-speed rebound adjuster of damper.front.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed">
      <Integer min="-1" max="1000" start="-1"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="damper.rear.lsc" valueReference="12" description="Rear low-speed compression adjuster of damper.rear.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed">
      <Integer min="-1" max="1000" start="-1"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="damper.rear.hsc" valueReference="13" description="Rear high-speed compression adjuster of damper.rear.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed">
      <Integer min="-1" max="1000" start="-1"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="damper.rear.lsr" valueReference="14" description="Rear low-speed rebound adjuster of damper.rear.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed">
      <Integer min="-1" max="1000" start="-1"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="damper.rear.hsr" valueReference="15" description="Rear high-speed rebound adjuster of damper.rear.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed">
      <Integer min="-1" max="1000" start="-1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="99" dependencies="152"/>
      <Unknown index="100" dependencies="153"/>
      <Unknown index="101" dependencies="154"/>
      <Unknown index="102" dependencies="159"/>
      <Unknown index="103" dependencies="160"/>
      <Unknown index="104" dependencies="161"/>
      <Unknown index="105" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="106" dependencies="157"/>
      <Unknown index="107" dependencies="158"/>
      <Unknown index="108" dependencies="164"/>
      <Unknown index="109" dependencies="165"/>
      <Unknown index="110" dependencies="157"/>
      <Unknown index="111" dependencies="158"/>
      <Unknown index="112" dependencies="157"/>
      <Unknown index="113" dependencies="158"/>
      <Unknown index="114" dependencies="157 164"/>
      <Unknown index="115" dependencies="158 165"/>
      <Unknown index="116" dependencies="164 166"/>
      <Unknown index="117" dependencies="165 167"/>
      <Unknown index="118" dependencies="152 153 154 157 159 160 161 164"/>
      <Unknown index="119" dependencies="152 153 154 158 159 160 161 165"/>
      <Unknown index="120" dependencies="152 153 154 157 159 160 161 162 164"/>
      <Unknown index="121" dependencies="152 153 154 158 159 160 161 163 165"/>
      <Unknown index="122" dependencies="152 153 154 157"/>
      <Unknown index="123" dependencies="152 153 154 158"/>
      <Unknown index="124" dependencies="162"/>
      <Unknown index="125" dependencies="163"/>
      <Unknown index="126" dependencies="91"/>
      <Unknown index="127" dependencies="92"/>
      <Unknown index="128" dependencies="152 154 157"/>
      <Unknown index="129" dependencies="152 154 158"/>
      <Unknown index="130" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="131" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="132" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="133" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="134" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="135" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="136" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="137" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="138" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="139" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="140" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="141" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="142" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="143" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="144" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="145" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="146" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="147" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="148" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="149" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="150" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
      <Unknown index="151" dependencies="91 92 152 153 154 157 158 159 160 161 162 163 164 165 166 167"/>
    </Outputs>
    <Derivatives>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="35" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 37 38 39 40 41 42"/>
      <Unknown index="36" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 37 38 39 40 41 42"/>
      <Unknown index="99" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="100" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="101" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="102" dependencies="9"/>
      <Unknown index="103" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="104" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="105" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="106" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="107" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="108" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="109" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="110" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="111" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="112" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="113" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="114" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="115" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="116" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="117" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="118" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="119" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="120" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="121" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="122" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="123" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="124" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="125" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="126" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="127" dependencies="79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="128" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="129" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="130" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="131" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="132" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="133" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="134" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="135" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="136" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="137" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="138" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="139" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="140" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="141" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="142" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="143" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="144" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="145" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="146" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="147" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="153" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="154" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="155" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="156" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="157" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="158" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="159" dependencies="9"/>
      <Unknown index="160" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="161" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="162" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="163" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="164" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="165" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="166" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="167" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="168" dependencies="9"/>
      <Unknown index="169" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="170" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="171" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="172" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="173" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="174" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="175" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="176" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="177" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="178" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="179" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="180" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="181" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="182" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
      <Unknown index="183" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 65 66 67 68 69 70 71 72 73 74 75 76 79 80 81 82 83 84 85 86 87 88 89 90 91 92"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
