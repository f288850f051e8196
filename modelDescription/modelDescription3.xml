<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="OrcaRallyCar" instantiationToken="{e1764751-8d45-5710-82e0-1f12fc4e750f}" description="ORCA FIA T1 off-road rally car: 7-DOF planar half car with gas-charged hysteretic dampers (Maniowski 2014)" author="ORCA optimiser project" version="0.1.0" copyright="ORCA optimiser project" license="MIT" generationTool="orca-rally-car build.rs" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="OrcaRallyCar" needsCompletedIntegratorStep="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
  <CoSimulation modelIdentifier="OrcaRallyCar" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" hasEventMode="false" maxOutputDerivativeOrder="0"/>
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
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Int32 name="road.profile" valueReference="1" description="Road profile: 0 flat, 1 single 1-cos bump (hopa), 2 1-cos waves (wavy), 3 ISO 8608 random road (road.iso_class, road.seed), 4 measured profile (road.file)" causality="parameter" variability="fixed" min="0" max="4" start="1"/>
    <Int32 name="road.iso_class" valueReference="2" description="ISO 8608 road class of road.profile = 3: 1..8 for A..H (G_d(0.1/m) = 16e-6 * 4^(class-1) m^3)" causality="parameter" variability="fixed" min="1" max="8" start="3"/>
    <Int32 name="road.seed" valueReference="3" description="Seed of the ISO 8608 random road (same seed, same road)" causality="parameter" variability="fixed" min="0" max="2147483647" start="1"/>
    <String name="road.file" valueReference="4" description="Measured road profile of road.profile = 4: CSV with header, distance [m] from the front wheel centre at t = 0 and height [m]; relative paths resolve against the FMU's resources folder" causality="parameter" variability="fixed"><Start value=""/></String>
    <Float64 name="road.height" valueReference="5" description="Bump height or wave peak-to-valley height" causality="parameter" variability="fixed" unit="m" min="0.0" max="0.5" start="0.14"/>
    <Float64 name="road.length" valueReference="6" description="Bump length or wavelength" causality="parameter" variability="fixed" unit="m" min="0.5" max="50.0" start="2.5"/>
    <Float64 name="road.start" valueReference="7" description="Start of the obstacle ahead of the front wheel centre at t = 0" causality="parameter" variability="fixed" unit="m" min="0.0" max="1000.0" start="1.5"/>
    <Float64 name="vehicle.v0" valueReference="8" description="Initial forward speed" causality="parameter" variability="fixed" unit="m/s" min="0.0" max="60.0" start="25.0"/>
    <Float64 name="vehicle.mass_body" valueReference="9" description="Sprung mass including crew and fuel" causality="parameter" variability="fixed" unit="kg" min="100.0" max="10000.0" start="1100.0"/>
    <Float64 name="vehicle.mass_front" valueReference="10" description="Front unsprung mass (whole axle)" causality="parameter" variability="fixed" unit="kg" min="5.0" max="2000.0" start="260.0"/>
    <Float64 name="vehicle.mass_rear" valueReference="11" description="Rear unsprung mass (whole axle)" causality="parameter" variability="fixed" unit="kg" min="5.0" max="2000.0" start="200.0"/>
    <Float64 name="vehicle.Jy" valueReference="12" description="Body pitch inertia about the CG" causality="parameter" variability="fixed" unit="kg.m2" min="10.0" max="20000.0" start="860.0"/>
    <Float64 name="vehicle.Jw_front" valueReference="13" description="Spin inertia of the two front wheels (2 x 2.1)" causality="parameter" variability="fixed" unit="kg.m2" min="0.05" max="100.0" start="4.2"/>
    <Float64 name="vehicle.Jw_rear" valueReference="14" description="Spin inertia of the two rear wheels (2 x 2.1)" causality="parameter" variability="fixed" unit="kg.m2" min="0.05" max="100.0" start="4.2"/>
    <Float64 name="vehicle.wheelbase" valueReference="15" description="Wheelbase" causality="parameter" variability="fixed" unit="m" min="1.0" max="6.0" start="2.75"/>
    <Float64 name="vehicle.l1" valueReference="16" description="Front axle to CG, horizontal" causality="parameter" variability="fixed" unit="m" min="0.2" max="5.8" start="1.3"/>
    <Float64 name="vehicle.h0" valueReference="17" description="CG height above the wheel-centre line" causality="parameter" variability="fixed" unit="m" min="0.0" max="2.0" start="0.3"/>
    <Float64 name="vehicle.arm_length" valueReference="18" description="Length of the front leading and rear trailing radius arms" causality="parameter" variability="fixed" unit="m" min="0.3" max="3.0" start="0.95"/>
    <Float64 name="vehicle.arm_angle" valueReference="19" description="Arm inclination at design position, positive with the pivot above the axle" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-0.6" max="0.6" start="0.15707963267948966"/>
    <Float64 name="vehicle.g" valueReference="20" description="Gravitational acceleration" causality="parameter" variability="fixed" unit="m/s2" min="1.0" max="30.0" start="9.81"/>
    <Float64 name="tyre.R0" valueReference="21" description="Tyre radius" causality="parameter" variability="fixed" unit="m" min="0.15" max="0.8" start="0.36"/>
    <Float64 name="tyre.Kt" valueReference="22" description="Radial tyre stiffness per axle (2 x K0)" causality="parameter" variability="fixed" unit="N/m" min="10000.0" max="10000000.0" start="480000.0"/>
    <Float64 name="tyre.Ct" valueReference="23" description="Radial tyre damping per axle" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="100000.0" start="1236.45"/>
    <Float64 name="tyre.mu" valueReference="24" description="Magic Formula peak factor D (friction coefficient)" causality="parameter" variability="fixed" min="0.0" max="2.0" start="0.9"/>
    <Float64 name="tyre.B" valueReference="25" description="Magic Formula stiffness factor" causality="parameter" variability="fixed" min="0.1" max="50.0" start="10.0"/>
    <Float64 name="tyre.C" valueReference="26" description="Magic Formula shape factor" causality="parameter" variability="fixed" min="0.5" max="3.0" start="1.65"/>
    <Float64 name="tyre.E" valueReference="27" description="Magic Formula curvature factor" causality="parameter" variability="fixed" min="-10.0" max="1.0" start="0.0"/>
    <Float64 name="tyre.v_eps" valueReference="28" description="Floor of the slip denominator" causality="parameter" variability="fixed" unit="m/s" min="0.01" max="10.0" start="1.0"/>
    <Float64 name="spring.front.k_main" valueReference="29" description="Front main spring rate (per axle)" causality="parameter" variability="fixed" unit="N/m" min="1000.0" max="2000000.0" start="80439.7"/>
    <Float64 name="spring.front.k_tender" valueReference="30" description="Front tender spring rate (per axle)" causality="parameter" variability="fixed" unit="N/m" min="1000.0" max="20000000.0" start="160879.0"/>
    <Float64 name="spring.rear.k_main" valueReference="31" description="Rear main spring rate (per axle)" causality="parameter" variability="fixed" unit="N/m" min="1000.0" max="2000000.0" start="86627.4"/>
    <Float64 name="spring.rear.k_tender" valueReference="32" description="Rear tender spring rate (per axle)" causality="parameter" variability="fixed" unit="N/m" min="1000.0" max="20000000.0" start="173255.0"/>
    <Float64 name="spring.crossover" valueReference="33" description="Stroke at which the tender spring goes solid" causality="parameter" variability="fixed" unit="m" min="-0.3" max="0.0" start="-0.05"/>
    <Float64 name="spring.front.preload" valueReference="34" description="Front spring preload at s = 0 (static load minus gas force)" causality="calculatedParameter" variability="fixed" unit="N"/>
    <Float64 name="spring.rear.preload" valueReference="35" description="Rear spring preload at s = 0 (static load minus gas force)" causality="calculatedParameter" variability="fixed" unit="N"/>
    <Float64 name="gas.rod_area" valueReference="36" description="Rod area per damper (20 mm rod)" causality="parameter" variability="fixed" unit="m2" min="1e-6" max="0.01" start="0.0003141592653589793"/>
    <Float64 name="gas.p0" valueReference="37" description="Absolute gas pressure at s = 0" causality="parameter" variability="fixed" unit="Pa" displayUnit="bar" min="100000.0" max="10000000.0" start="1300000.0"/>
    <Float64 name="gas.volume" valueReference="38" description="Gas volume per damper at s = 0" causality="parameter" variability="fixed" unit="m3" min="1e-6" max="0.01" start="0.0002"/>
    <Float64 name="gas.n" valueReference="39" description="Polytropic index" causality="parameter" variability="fixed" min="1.0" max="1.67" start="1.3"/>
    <Float64 name="gas.p_atm" valueReference="40" description="Ambient pressure" causality="parameter" variability="fixed" unit="Pa" displayUnit="bar" min="0.0" max="200000.0" start="100000.0"/>
    <Int32 name="gas.dampers_per_axle" valueReference="41" description="Number of dampers per axle" causality="parameter" variability="fixed" min="1" max="8" start="4"/>
    <Float64 name="damper.front.c_ls_comp" valueReference="42" description="Front low-speed compression slope (set0)" causality="parameter" variability="fixed" unit="N.s/m" min="10.0" max="10000000.0" start="12903.7"/>
    <Float64 name="damper.front.c_hs_comp" valueReference="43" description="Front high-speed compression slope (set0)" causality="parameter" variability="fixed" unit="N.s/m" min="10.0" max="10000000.0" start="1470.41"/>
    <Float64 name="damper.front.c_ls_reb" valueReference="44" description="Front low-speed rebound slope (set0)" causality="parameter" variability="fixed" unit="N.s/m" min="10.0" max="10000000.0" start="83129.8"/>
    <Float64 name="damper.front.c_hs_reb" valueReference="45" description="Front high-speed rebound slope (set0)" causality="parameter" variability="fixed" unit="N.s/m" min="10.0" max="10000000.0" start="5580.2"/>
    <Float64 name="damper.front.d1" valueReference="46" description="Front adjuster d1: low-speed compression multiplier" causality="parameter" variability="fixed" min="0.05" max="20.0" start="1.0"/>
    <Float64 name="damper.front.d2" valueReference="47" description="Front adjuster d2: high-speed compression multiplier" causality="parameter" variability="fixed" min="0.05" max="20.0" start="1.0"/>
    <Float64 name="damper.front.d3" valueReference="48" description="Front adjuster d3: low-speed rebound multiplier" causality="parameter" variability="fixed" min="0.05" max="20.0" start="1.0"/>
    <Float64 name="damper.front.d4" valueReference="49" description="Front adjuster d4: high-speed rebound multiplier" causality="parameter" variability="fixed" min="0.05" max="20.0" start="1.0"/>
    <Float64 name="damper.rear.c_ls_comp" valueReference="50" description="Rear low-speed compression slope (set0)" causality="parameter" variability="fixed" unit="N.s/m" min="10.0" max="10000000.0" start="13066.4"/>
    <Float64 name="damper.rear.c_hs_comp" valueReference="51" description="Rear high-speed compression slope (set0)" causality="parameter" variability="fixed" unit="N.s/m" min="10.0" max="10000000.0" start="4089.66"/>
    <Float64 name="damper.rear.c_ls_reb" valueReference="52" description="Rear low-speed rebound slope (set0)" causality="parameter" variability="fixed" unit="N.s/m" min="10.0" max="10000000.0" start="60016.0"/>
    <Float64 name="damper.rear.c_hs_reb" valueReference="53" description="Rear high-speed rebound slope (set0)" causality="parameter" variability="fixed" unit="N.s/m" min="10.0" max="10000000.0" start="9975.72"/>
    <Float64 name="damper.rear.d1" valueReference="54" description="Rear adjuster d1: low-speed compression multiplier" causality="parameter" variability="fixed" min="0.05" max="20.0" start="1.0"/>
    <Float64 name="damper.rear.d2" valueReference="55" description="Rear adjuster d2: high-speed compression multiplier" causality="parameter" variability="fixed" min="0.05" max="20.0" start="1.0"/>
    <Float64 name="damper.rear.d3" valueReference="56" description="Rear adjuster d3: low-speed rebound multiplier" causality="parameter" variability="fixed" min="0.05" max="20.0" start="1.0"/>
    <Float64 name="damper.rear.d4" valueReference="57" description="Rear adjuster d4: high-speed rebound multiplier" causality="parameter" variability="fixed" min="0.05" max="20.0" start="1.0"/>
    <Float64 name="damper.v_knee_comp" valueReference="58" description="Compression knee velocity (fixed by the adjusters)" causality="parameter" variability="fixed" unit="m/s" min="0.001" max="5.0" start="0.12"/>
    <Float64 name="damper.v_knee_reb" valueReference="59" description="Rebound knee velocity (fixed by the adjusters)" causality="parameter" variability="fixed" unit="m/s" min="0.001" max="5.0" start="0.1"/>
    <String name="damper.front.table" valueReference="60" description="Measured front damper curve (empty: the parametric backbone): CSV with header, stroke velocity [m/s] and force [N] of the axle's dampers together, rebound positive; relative paths resolve against the FMU's resources folder" causality="parameter" variability="fixed"><Start value=""/></String>
    <String name="damper.rear.table" valueReference="61" description="Measured rear damper curve (empty: the parametric backbone), as damper.front.table" causality="parameter" variability="fixed"><Start value=""/></String>
    <Float64 name="damper.k_h" valueReference="62" description="Hysteresis (series) stiffness per axle; 0 switches the damper off" causality="parameter" variability="fixed" unit="N/m" min="0.0" max="1000000000.0" start="3991260.0"/>
    <Boolean name="damper.hysteresis" valueReference="63" description="Maxwell hysteresis element on; false uses the backbone force directly" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="stop.bump.s" valueReference="64" description="Hydraulic bump stop engagement stroke" causality="parameter" variability="fixed" unit="m" min="-0.4" max="0.0" start="-0.13979"/>
    <Float64 name="stop.bump.k" valueReference="65" description="Bump stop linear spring term" causality="parameter" variability="fixed" unit="N/m" min="0.0" max="1000000000.0" start="100000.0"/>
    <Float64 name="stop.bump.k3" valueReference="66" description="Bump stop cubic spring term" causality="parameter" variability="fixed" unit="N/m3" min="0.0" max="1000000000000.0" start="20000000.0"/>
    <Float64 name="stop.bump.c" valueReference="67" description="Bump stop damping at full engagement" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="10000000.0" start="5228.27"/>
    <Float64 name="stop.bump.ramp" valueReference="68" description="Engagement depth over which the bump stop damping ramps in" causality="parameter" variability="fixed" unit="m" min="0.0001" max="0.2" start="0.01"/>
    <Float64 name="stop.metal.s" valueReference="69" description="Metal stop stroke" causality="parameter" variability="fixed" unit="m" min="-0.5" max="0.0" start="-0.17"/>
    <Float64 name="stop.metal.k" valueReference="70" description="Metal stop stiffness" causality="parameter" variability="fixed" unit="N/m" min="0.0" max="10000000000.0" start="5000000.0"/>
    <Float64 name="stop.metal.c" valueReference="71" description="Metal stop damping" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="100000000.0" start="20000.0"/>
    <Float64 name="stop.rebound.s" valueReference="72" description="Rebound stop stroke" causality="parameter" variability="fixed" unit="m" min="0.0" max="0.5" start="0.08"/>
    <Float64 name="stop.rebound.k" valueReference="73" description="Rebound stop stiffness" causality="parameter" variability="fixed" unit="N/m" min="0.0" max="10000000000.0" start="500000.0"/>
    <Float64 name="stop.rebound.c" valueReference="74" description="Rebound stop damping" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="100000000.0" start="5000.0"/>
    <Float64 name="stop.rebound.ramp" valueReference="75" description="Engagement depth over which the rebound stop damping ramps in" causality="parameter" variability="fixed" unit="m" min="0.0001" max="0.2" start="0.005"/>
    <Float64 name="seat.x" valueReference="76" description="Driver seat x in the body frame (forward of the CG positive)" causality="parameter" variability="fixed" unit="m" min="-4.0" max="4.0" start="-0.654044"/>
    <Float64 name="seat.z" valueReference="77" description="Driver seat z in the body frame" causality="parameter" variability="fixed" unit="m" min="-2.0" max="2.0" start="0.0"/>
    <Float64 name="driver.acc.torque" valueReference="78" description="Drive torque amplitude (total, both axles)" causality="parameter" variability="fixed" unit="N.m" min="0.0" max="50000.0" start="0.0"/>
    <Float64 name="driver.acc.t0" valueReference="79" description="Drive torque ramp-up start" causality="parameter" variability="fixed" unit="s" min="0.0" max="1000000.0" start="0.0"/>
    <Float64 name="driver.acc.t1" valueReference="80" description="Drive torque ramp-up end" causality="parameter" variability="fixed" unit="s" min="0.0" max="1000000.0" start="0.1"/>
    <Float64 name="driver.acc.t2" valueReference="81" description="Drive torque ramp-down start" causality="parameter" variability="fixed" unit="s" min="0.0" max="1000000.0" start="1.5"/>
    <Float64 name="driver.acc.t3" valueReference="82" description="Drive torque ramp-down end" causality="parameter" variability="fixed" unit="s" min="0.0" max="1000000.0" start="1.6"/>
    <Float64 name="driver.brake.torque" valueReference="83" description="Brake torque magnitude (total, both axles)" causality="parameter" variability="fixed" unit="N.m" min="0.0" max="50000.0" start="0.0"/>
    <Float64 name="driver.brake.t0" valueReference="84" description="Brake torque ramp-up start" causality="parameter" variability="fixed" unit="s" min="0.0" max="1000000.0" start="0.0"/>
    <Float64 name="driver.brake.t1" valueReference="85" description="Brake torque ramp-up end" causality="parameter" variability="fixed" unit="s" min="0.0" max="1000000.0" start="0.1"/>
    <Float64 name="driver.brake.t2" valueReference="86" description="Brake torque ramp-down start" causality="parameter" variability="fixed" unit="s" min="0.0" max="1000000.0" start="1.5"/>
    <Float64 name="driver.brake.t3" valueReference="87" description="Brake torque ramp-down end" causality="parameter" variability="fixed" unit="s" min="0.0" max="1000000.0" start="1.6"/>
    <Float64 name="driver.split_drive" valueReference="88" description="Share of the drive torque on the front axle" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.5"/>
    <Float64 name="driver.split_brake" valueReference="89" description="Share of the brake torque on the front axle" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.6"/>
    <Float64 name="driver.torque_front" valueReference="90" description="Extra wheel torque on the front axle, added to the driver functions" causality="input" variability="continuous" unit="N.m" min="-50000.0" max="50000.0" start="0.0"/>
    <Float64 name="driver.torque_rear" valueReference="91" description="Extra wheel torque on the rear axle, added to the driver functions" causality="input" variability="continuous" unit="N.m" min="-50000.0" max="50000.0" start="0.0"/>
    <Float64 name="solver.rtol" valueReference="92" description="Relative tolerance of the Dormand-Prince integrator" causality="parameter" variability="fixed" min="1e-12" max="0.01" start="1e-6"/>
    <Float64 name="solver.atol_position" valueReference="93" description="Absolute tolerance of positions and angles" causality="parameter" variability="fixed" min="1e-15" max="1.0" start="1e-6"/>
    <Float64 name="solver.atol_velocity" valueReference="94" description="Absolute tolerance of velocities and rates" causality="parameter" variability="fixed" min="1e-15" max="10.0" start="1e-5"/>
    <Float64 name="solver.atol_force" valueReference="95" description="Absolute tolerance of the damper-force states" causality="parameter" variability="fixed" unit="N" min="1e-12" max="1000.0" start="0.01"/>
    <Float64 name="solver.h_max" valueReference="96" description="Largest internal step" causality="parameter" variability="fixed" unit="s" min="1e-6" max="1.0" start="0.01"/>
    <Float64 name="solver.h_min" valueReference="97" description="Step-size floor; a step below it ends the run with fmi2Discard" causality="parameter" variability="fixed" unit="s" min="1e-15" max="0.001" start="1e-10"/>
    <Float64 name="body.x" valueReference="98" description="Body CG forward position" causality="output" variability="continuous" unit="m"/>
    <Float64 name="body.z" valueReference="99" description="Body CG height" causality="output" variability="continuous" unit="m"/>
    <Float64 name="body.pitch" valueReference="100" description="Body pitch angle, positive nose down" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="body.vx" valueReference="101" description="Body CG forward speed" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="body.vz" valueReference="102" description="Body CG vertical speed" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="body.pitch_rate" valueReference="103" description="Body pitch rate" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="seat.az" valueReference="104" description="Driver seat vertical acceleration, world vertical, gravity excluded" causality="output" variability="continuous" unit="m/s2" displayUnit="g"/>
    <Float64 name="suspension.front.stroke" valueReference="105" description="Front stroke, negative in compression" causality="output" variability="continuous" unit="m"/>
    <Float64 name="suspension.rear.stroke" valueReference="106" description="Rear stroke, negative in compression" causality="output" variability="continuous" unit="m"/>
    <Float64 name="suspension.front.velocity" valueReference="107" description="Front stroke velocity" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="suspension.rear.velocity" valueReference="108" description="Rear stroke velocity" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="suspension.front.spring_force" valueReference="109" description="Front main+tender spring force" causality="output" variability="continuous" unit="N"/>
    <Float64 name="suspension.rear.spring_force" valueReference="110" description="Rear main+tender spring force" causality="output" variability="continuous" unit="N"/>
    <Float64 name="suspension.front.gas_force" valueReference="111" description="Front damper gas force" causality="output" variability="continuous" unit="N"/>
    <Float64 name="suspension.rear.gas_force" valueReference="112" description="Rear damper gas force" causality="output" variability="continuous" unit="N"/>
    <Float64 name="suspension.front.stop_force" valueReference="113" description="Front bump, metal and rebound stop force" causality="output" variability="continuous" unit="N"/>
    <Float64 name="suspension.rear.stop_force" valueReference="114" description="Rear bump, metal and rebound stop force" causality="output" variability="continuous" unit="N"/>
    <Float64 name="damper.front.force" valueReference="115" description="Front hydraulic damper force, positive in rebound" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="damper.rear.force" valueReference="116" description="Rear hydraulic damper force, positive in rebound" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="tyre.front.Fz" valueReference="117" description="Front wheel normal load" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="tyre.rear.Fz" valueReference="118" description="Rear wheel normal load" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="tyre.front.Fx" valueReference="119" description="Front longitudinal tyre force" causality="output" variability="continuous" unit="N"/>
    <Float64 name="tyre.rear.Fx" valueReference="120" description="Rear longitudinal tyre force" causality="output" variability="continuous" unit="N"/>
    <Float64 name="tyre.front.deflection" valueReference="121" description="Front radial tyre deflection, negative when airborne" causality="output" variability="continuous" unit="m"/>
    <Float64 name="tyre.rear.deflection" valueReference="122" description="Rear radial tyre deflection, negative when airborne" causality="output" variability="continuous" unit="m"/>
    <Float64 name="wheel.front.omega" valueReference="123" description="Front wheel spin rate" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="wheel.rear.omega" valueReference="124" description="Rear wheel spin rate" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="wheel.front.torque" valueReference="125" description="Total wheel torque on the front axle (driver functions + input)" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="wheel.rear.torque" valueReference="126" description="Total wheel torque on the rear axle (driver functions + input)" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="road.front.height" valueReference="127" description="Road height under the front wheel centre" causality="output" variability="continuous" unit="m"/>
    <Float64 name="road.rear.height" valueReference="128" description="Road height under the rear wheel centre" causality="output" variability="continuous" unit="m"/>
    <Float64 name="objective.peak_pitch" valueReference="129" description="max |pitch| over the 1 kHz grid from the start time" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="objective.peak_az" valueReference="130" description="max |seat a_z| over the 1 kHz grid" causality="output" variability="continuous" unit="m/s2" displayUnit="g"/>
    <Float64 name="objective.std_az" valueReference="131" description="Population std of seat a_z over the 1 kHz grid" causality="output" variability="continuous" unit="m/s2" displayUnit="g"/>
    <Float64 name="objective.std_Fz_front" valueReference="132" description="Population std of the front normal load" causality="output" variability="continuous" unit="N"/>
    <Float64 name="objective.std_Fz_rear" valueReference="133" description="Population std of the rear normal load" causality="output" variability="continuous" unit="N"/>
    <Float64 name="objective.max_std_Fz" valueReference="134" description="max of the front and rear normal-load std" causality="output" variability="continuous" unit="N"/>
    <Float64 name="objective.max_compression_front" valueReference="135" description="Largest front compression (-stroke, at least 0) over the 1 kHz grid" causality="output" variability="continuous" unit="m"/>
    <Float64 name="objective.max_compression_rear" valueReference="136" description="Largest rear compression (-stroke, at least 0) over the 1 kHz grid" causality="output" variability="continuous" unit="m"/>
    <Float64 name="objective.max_coil_force_front" valueReference="137" description="Largest |front coilover force| (springs, gas, stops and damper) over the 1 kHz grid" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="objective.max_coil_force_rear" valueReference="138" description="Largest |rear coilover force| (springs, gas, stops and damper) over the 1 kHz grid" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="objective.peak_ax" valueReference="139" description="max |seat horizontal acceleration| (world frame) over the 1 kHz grid" causality="output" variability="continuous" unit="m/s2" displayUnit="g"/>
    <Float64 name="objective.speed_loss" valueReference="140" description="Loss of forward speed: body vx at the first sample minus its minimum since" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="objective.settling_time" valueReference="141" description="From the last landing (end of a phase with both tyres unloaded) to the last sample with |pitch rate| &gt; 0.1 rad/s; 0 without a landing" causality="output" variability="continuous" unit="s"/>
    <Float64 name="objective.jump_length" valueReference="142" description="Body x travelled during the longest phase with both tyres unloaded" causality="output" variability="continuous" unit="m"/>
    <Float64 name="objective.jump_height" valueReference="143" description="Highest body CG height in that flight above its height at the first sample" causality="output" variability="continuous" unit="m"/>
    <Float64 name="objective.az_wk_rms" valueReference="144" description="ISO 2631-1 frequency-weighted r.m.s. of seat a_z (W_k: band limiting 0.4-100 Hz, a-v transition 12.5 Hz, upward step 2.37/3.35 Hz; bilinear at 1 kHz) over the 1 kHz grid" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="objective.vdv" valueReference="145" description="ISO 2631-1 vibration dose value of the W_k-weighted seat a_z, (sum a_w^4 dt)^(1/4), over the 1 kHz grid" causality="output" variability="continuous" unit="m/s1.75"/>
    <Float64 name="seat.accel_x" valueReference="146" description="Driver seat horizontal acceleration, world horizontal, positive forward" causality="output" variability="continuous" unit="m/s2" displayUnit="g"/>
    <Int32 name="objective.samples" valueReference="147" description="Number of 1 kHz samples accumulated" causality="output" variability="discrete"/>
    <Int32 name="solver.rhs_evaluations" valueReference="148" description="Right-hand-side evaluations of the integrator so far" causality="output" variability="discrete"/>
    <Int32 name="solver.steps_accepted" valueReference="149" description="Accepted integrator steps so far" causality="output" variability="discrete"/>
    <Int32 name="solver.steps_rejected" valueReference="150" description="Rejected integrator steps so far" causality="output" variability="discrete"/>
    <Float64 name="state.body_x" valueReference="151" description="Continuous state 1 of 16 (Model Exchange): Body CG horizontal position X" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="state.body_z" valueReference="152" description="Continuous state 2 of 16 (Model Exchange): Body CG height Z" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="state.body_pitch" valueReference="153" description="Continuous state 3 of 16 (Model Exchange): Body pitch angle phi (nose down positive, as body.pitch)" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="state.wheel_front_angle" valueReference="154" description="Continuous state 4 of 16 (Model Exchange): Front wheel rotation angle" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="state.wheel_rear_angle" valueReference="155" description="Continuous state 5 of 16 (Model Exchange): Rear wheel rotation angle" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="state.stroke_front" valueReference="156" description="Continuous state 6 of 16 (Model Exchange): Front suspension stroke s_f" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="state.stroke_rear" valueReference="157" description="Continuous state 7 of 16 (Model Exchange): Rear suspension stroke s_r" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="state.body_vx" valueReference="158" description="Continuous state 8 of 16 (Model Exchange): Body CG horizontal velocity" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="state.body_vz" valueReference="159" description="Continuous state 9 of 16 (Model Exchange): Body CG vertical velocity" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="state.body_pitch_rate" valueReference="160" description="Continuous state 10 of 16 (Model Exchange): Body pitch rate" causality="local" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="state.wheel_front_spin" valueReference="161" description="Continuous state 11 of 16 (Model Exchange): Front wheel spin rate" causality="local" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="state.wheel_rear_spin" valueReference="162" description="Continuous state 12 of 16 (Model Exchange): Rear wheel spin rate" causality="local" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="state.stroke_front_rate" valueReference="163" description="Continuous state 13 of 16 (Model Exchange): Front stroke rate" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="state.stroke_rear_rate" valueReference="164" description="Continuous state 14 of 16 (Model Exchange): Rear stroke rate" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="state.damper_front_force" valueReference="165" description="Continuous state 15 of 16 (Model Exchange): Front damper force (Maxwell hysteresis state; without hysteresis its derivative is 0)" causality="local" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="state.damper_rear_force" valueReference="166" description="Continuous state 16 of 16 (Model Exchange): Rear damper force (Maxwell hysteresis state; without hysteresis its derivative is 0)" causality="local" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="der(state.body_x)" valueReference="167" description="Time derivative of state.body_x" causality="local" variability="continuous" initial="calculated" derivative="151" unit="m/s"/>
    <Float64 name="der(state.body_z)" valueReference="168" description="Time derivative of state.body_z" causality="local" variability="continuous" initial="calculated" derivative="152" unit="m/s"/>
    <Float64 name="der(state.body_pitch)" valueReference="169" description="Time derivative of state.body_pitch" causality="local" variability="continuous" initial="calculated" derivative="153" unit="rad/s"/>
    <Float64 name="der(state.wheel_front_angle)" valueReference="170" description="Time derivative of state.wheel_front_angle" causality="local" variability="continuous" initial="calculated" derivative="154" unit="rad/s"/>
    <Float64 name="der(state.wheel_rear_angle)" valueReference="171" description="Time derivative of state.wheel_rear_angle" causality="local" variability="continuous" initial="calculated" derivative="155" unit="rad/s"/>
    <Float64 name="der(state.stroke_front)" valueReference="172" description="Time derivative of state.stroke_front" causality="local" variability="continuous" initial="calculated" derivative="156" unit="m/s"/>
    <Float64 name="der(state.stroke_rear)" valueReference="173" description="Time derivative of state.stroke_rear" causality="local" variability="continuous" initial="calculated" derivative="157" unit="m/s"/>
    <Float64 name="der(state.body_vx)" valueReference="174" description="Time derivative of state.body_vx" causality="local" variability="continuous" initial="calculated" derivative="158" unit="m/s2"/>
    <Float64 name="der(state.body_vz)" valueReference="175" description="Time derivative of state.body_vz" causality="local" variability="continuous" initial="calculated" derivative="159" unit="m/s2"/>
    <Float64 name="der(state.body_pitch_rate)" valueReference="176" description="Time derivative of state.body_pitch_rate" causality="local" variability="continuous" initial="calculated" derivative="160" unit="rad/s2"/>
    <Float64 name="der(state.wheel_front_spin)" valueReference="177" description="Time derivative of state.wheel_front_spin" causality="local" variability="continuous" initial="calculated" derivative="161" unit="rad/s2"/>
    <Float64 name="der(state.wheel_rear_spin)" valueReference="178" description="Time derivative of state.wheel_rear_spin" causality="local" variability="continuous" initial="calculated" derivative="162" unit="rad/s2"/>
    <Float64 name="der(state.stroke_front_rate)" valueReference="179" description="Time derivative of state.stroke_front_rate" causality="local" variability="continuous" initial="calculated" derivative="163" unit="m/s2"/>
    <Float64 name="der(state.stroke_rear_rate)" valueReference="180" description="Time derivative of state.stroke_rear_rate" causality="local" variability="continuous" initial="calculated" derivative="164" unit="m/s2"/>
    <Float64 name="der(state.damper_front_force)" valueReference="181" description="Time derivative of state.damper_front_force" causality="local" variability="continuous" initial="calculated" derivative="165" unit="N/s"/>
    <Float64 name="der(state.damper_rear_force)" valueReference="182" description="Time derivative of state.damper_rear_force" causality="local" variability="continuous" initial="calculated" derivative="166" unit="N/s"/>
    <String name="damper.front.clicks" valueReference="183" description="Click map of the front dampers (empty: none): CSV of dyno curves measured at click settings, columns lsc, hsc, lsr, hsr, velocity [m/s], force [N] of the axle's dampers together, rebound positive, after a range: and a reference: line (docs/own-car.md); the curve at damper.front.lsc..hsr replaces the backbone, as damper.front.table does; relative paths resolve against the FMU's resources folder" causality="parameter" variability="fixed"><Start value=""/></String>
    <String name="damper.rear.clicks" valueReference="184" description="Click map of the rear dampers (empty: none), as damper.front.clicks" causality="parameter" variability="fixed"><Start value=""/></String>
    <Int32 name="damper.front.lsc" valueReference="185" description="Front low-speed compression adjuster of damper.front.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed" min="-1" max="1000" start="-1"/>
    <Int32 name="damper.front.hsc" valueReference="186" description="Front high-speed compression adjuster of damper.front.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed" min="-1" max="1000" start="-1"/>
    <Int32 name="damper.front.lsr" valueReference="187" description="Front low-speed rebound adjuster of damper.front.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed" min="-1" max="1000" start="-1"/>
    <Int32 name="damper.front.hsr" valueReference="188" description="Front high-speed rebound adjuster of damper.front.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed" min="-1" max="1000" start="-1"/>
    <Int32 name="damper.rear.lsc" valueReference="189" description="Rear low-speed compression adjuster of damper.rear.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed" min="-1" max="1000" start="-1"/>
    <Int32 name="damper.rear.hsc" valueReference="190" description="Rear high-speed compression adjuster of damper.rear.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed" min="-1" max="1000" start="-1"/>
    <Int32 name="damper.rear.lsr" valueReference="191" description="Rear low-speed rebound adjuster of damper.rear.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed" min="-1" max="1000" start="-1"/>
    <Int32 name="damper.rear.hsr" valueReference="192" description="Rear high-speed rebound adjuster of damper.rear.clicks, clicks from closed (-1: the map's reference setting); a setting outside the map's measured range is refused" causality="parameter" variability="fixed" min="-1" max="1000" start="-1"/>
    <Float64 name="event_indicator.front.tyre_deflection" valueReference="193" description="Event indicator 1 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.tyre_radial_force" valueReference="194" description="Event indicator 2 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.slip_denominator" valueReference="195" description="Event indicator 3 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.tender_crossover" valueReference="196" description="Event indicator 4 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.spring_force" valueReference="197" description="Event indicator 5 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.bump_engaged" valueReference="198" description="Event indicator 6 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.bump_ramp_end" valueReference="199" description="Event indicator 7 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.bump_damping_direction" valueReference="200" description="Event indicator 8 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.bump_force" valueReference="201" description="Event indicator 9 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.metal_engaged" valueReference="202" description="Event indicator 10 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.metal_force" valueReference="203" description="Event indicator 11 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.rebound_engaged" valueReference="204" description="Event indicator 12 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.rebound_ramp_end" valueReference="205" description="Event indicator 13 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.rebound_damping_direction" valueReference="206" description="Event indicator 14 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.rebound_force" valueReference="207" description="Event indicator 15 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.damper_branch" valueReference="208" description="Event indicator 16 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.road_segment_start" valueReference="209" description="Event indicator 17 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.front.road_segment_end" valueReference="210" description="Event indicator 18 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.tyre_deflection" valueReference="211" description="Event indicator 19 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.tyre_radial_force" valueReference="212" description="Event indicator 20 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.slip_denominator" valueReference="213" description="Event indicator 21 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.tender_crossover" valueReference="214" description="Event indicator 22 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.spring_force" valueReference="215" description="Event indicator 23 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.bump_engaged" valueReference="216" description="Event indicator 24 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.bump_ramp_end" valueReference="217" description="Event indicator 25 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.bump_damping_direction" valueReference="218" description="Event indicator 26 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.bump_force" valueReference="219" description="Event indicator 27 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.metal_engaged" valueReference="220" description="Event indicator 28 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.metal_force" valueReference="221" description="Event indicator 29 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.rebound_engaged" valueReference="222" description="Event indicator 30 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.rebound_ramp_end" valueReference="223" description="Event indicator 31 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.rebound_damping_direction" valueReference="224" description="Event indicator 32 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.rebound_force" valueReference="225" description="Event indicator 33 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.damper_branch" valueReference="226" description="Event indicator 34 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.road_segment_start" valueReference="227" description="Event indicator 35 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rear.road_segment_end" valueReference="228" description="Event indicator 36 of 36: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="98" dependencies="151"/>
    <Output valueReference="99" dependencies="152"/>
    <Output valueReference="100" dependencies="153"/>
    <Output valueReference="101" dependencies="158"/>
    <Output valueReference="102" dependencies="159"/>
    <Output valueReference="103" dependencies="160"/>
    <Output valueReference="104" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="105" dependencies="156"/>
    <Output valueReference="106" dependencies="157"/>
    <Output valueReference="107" dependencies="163"/>
    <Output valueReference="108" dependencies="164"/>
    <Output valueReference="109" dependencies="156"/>
    <Output valueReference="110" dependencies="157"/>
    <Output valueReference="111" dependencies="156"/>
    <Output valueReference="112" dependencies="157"/>
    <Output valueReference="113" dependencies="156 163"/>
    <Output valueReference="114" dependencies="157 164"/>
    <Output valueReference="115" dependencies="163 165"/>
    <Output valueReference="116" dependencies="164 166"/>
    <Output valueReference="117" dependencies="151 152 153 156 158 159 160 163"/>
    <Output valueReference="118" dependencies="151 152 153 157 158 159 160 164"/>
    <Output valueReference="119" dependencies="151 152 153 156 158 159 160 161 163"/>
    <Output valueReference="120" dependencies="151 152 153 157 158 159 160 162 164"/>
    <Output valueReference="121" dependencies="151 152 153 156"/>
    <Output valueReference="122" dependencies="151 152 153 157"/>
    <Output valueReference="123" dependencies="161"/>
    <Output valueReference="124" dependencies="162"/>
    <Output valueReference="125" dependencies="90"/>
    <Output valueReference="126" dependencies="91"/>
    <Output valueReference="127" dependencies="151 153 156"/>
    <Output valueReference="128" dependencies="151 153 157"/>
    <Output valueReference="129" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="130" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="131" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="132" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="133" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="134" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="135" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="136" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="137" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="138" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="139" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="140" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="141" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="142" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="143" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="144" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="145" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="146" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="147" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="148" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="149" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <Output valueReference="150" dependencies="90 91 151 152 153 156 157 158 159 160 161 162 163 164 165 166"/>
    <ContinuousStateDerivative valueReference="167"/>
    <ContinuousStateDerivative valueReference="168"/>
    <ContinuousStateDerivative valueReference="169"/>
    <ContinuousStateDerivative valueReference="170"/>
    <ContinuousStateDerivative valueReference="171"/>
    <ContinuousStateDerivative valueReference="172"/>
    <ContinuousStateDerivative valueReference="173"/>
    <ContinuousStateDerivative valueReference="174"/>
    <ContinuousStateDerivative valueReference="175"/>
    <ContinuousStateDerivative valueReference="176"/>
    <ContinuousStateDerivative valueReference="177"/>
    <ContinuousStateDerivative valueReference="178"/>
    <ContinuousStateDerivative valueReference="179"/>
    <ContinuousStateDerivative valueReference="180"/>
    <ContinuousStateDerivative valueReference="181"/>
    <ContinuousStateDerivative valueReference="182"/>
    <InitialUnknown valueReference="34" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 36 37 38 39 40 41"/>
    <InitialUnknown valueReference="35" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 36 37 38 39 40 41"/>
    <InitialUnknown valueReference="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="101" dependencies="8"/>
    <InitialUnknown valueReference="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="125" dependencies="78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="126" dependencies="78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="147" dependencies=""/>
    <InitialUnknown valueReference="148" dependencies=""/>
    <InitialUnknown valueReference="149" dependencies=""/>
    <InitialUnknown valueReference="150" dependencies=""/>
    <InitialUnknown valueReference="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="158" dependencies="8"/>
    <InitialUnknown valueReference="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="167" dependencies="8"/>
    <InitialUnknown valueReference="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="169" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <InitialUnknown valueReference="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 36 37 38 39 40 41 64 65 66 67 68 69 70 71 72 73 74 75 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    <EventIndicator valueReference="193"/>
    <EventIndicator valueReference="194"/>
    <EventIndicator valueReference="195"/>
    <EventIndicator valueReference="196"/>
    <EventIndicator valueReference="197"/>
    <EventIndicator valueReference="198"/>
    <EventIndicator valueReference="199"/>
    <EventIndicator valueReference="200"/>
    <EventIndicator valueReference="201"/>
    <EventIndicator valueReference="202"/>
    <EventIndicator valueReference="203"/>
    <EventIndicator valueReference="204"/>
    <EventIndicator valueReference="205"/>
    <EventIndicator valueReference="206"/>
    <EventIndicator valueReference="207"/>
    <EventIndicator valueReference="208"/>
    <EventIndicator valueReference="209"/>
    <EventIndicator valueReference="210"/>
    <EventIndicator valueReference="211"/>
    <EventIndicator valueReference="212"/>
    <EventIndicator valueReference="213"/>
    <EventIndicator valueReference="214"/>
    <EventIndicator valueReference="215"/>
    <EventIndicator valueReference="216"/>
    <EventIndicator valueReference="217"/>
    <EventIndicator valueReference="218"/>
    <EventIndicator valueReference="219"/>
    <EventIndicator valueReference="220"/>
    <EventIndicator valueReference="221"/>
    <EventIndicator valueReference="222"/>
    <EventIndicator valueReference="223"/>
    <EventIndicator valueReference="224"/>
    <EventIndicator valueReference="225"/>
    <EventIndicator valueReference="226"/>
    <EventIndicator valueReference="227"/>
    <EventIndicator valueReference="228"/>
  </ModelStructure>
</fmiModelDescription>
