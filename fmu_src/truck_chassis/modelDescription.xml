<?xml version="1.0" encoding="UTF-8"?>
<!-- The one source of the chassis FMU's interface: the build generates its
     value references (build/truck_chassis/generated/value_refs.h) from this
     file. The model is the truck of docs/vehicle.md. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="TruckChassis"
  guid="{4b1f6a2e-8c3d-4f57-9a1e-2d7c5e90b613}"
  description="Rigid truck chassis in heave z and roll phi on a spring and a damper each side, carrying the telescopic boom at its turret: takes the boom's root loads, gives the turret's motion (the boom's base inputs), the roll, the heave and the wheel loads. Linear, small angles; exact over a communication step with the inputs held."
  version="1.0.0"
  generationTool="TelescopicBeam CMake build"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="TruckChassis"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <!-- sources/ of the FMU, flat: every .cpp the binary is built from (the
         build refuses a list that differs). fmi2_functions.cpp comes first:
         it stops a pre-C++17 compiler with an #error that says so. -->
    <SourceFiles>
      <File name="fmi2_functions.cpp"/>
      <File name="byte_stream.cpp"/>
      <File name="call_sequence.cpp"/>
      <File name="fmu_state.cpp"/>
      <File name="instance.cpp"/>
      <File name="lifecycle.cpp"/>
      <File name="logging.cpp"/>
      <File name="model_identity.cpp"/>
      <File name="state_io.cpp"/>
      <File name="stepping.cpp"/>
      <File name="values.cpp"/>
      <File name="variable_table.cpp"/>
      <File name="model.cpp"/>
      <File name="chassis_model.cpp"/>
      <File name="chassis_parameters.cpp"/>
      <File name="zoh_transition.cpp"/>
    </SourceFiles>
  </CoSimulation>

  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m"><BaseUnit kg="1" m="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error: the call, the variable, its value and the allowed range"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logEvents" description="Model events: a wheel lifting off (a wheel load below zero, where the linear model ends), FMU state save/restore"/>
    <Category name="logAll" description="Every fmi2 call with its arguments"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>

  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="F_root" valueReference="1" causality="input" variability="continuous"
      description="Force of the boom on the turret along the boom's -u (down at rest): the boom FMU's F_root">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="M_root" valueReference="2" causality="input" variability="continuous"
      description="Moment of the boom on the turret, positive tip-down (towards -phi): the boom FMU's M_root">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="m_boom" valueReference="3" causality="input" variability="continuous"
      description="Mass of the boom and its moving mass (the boom FMU's m_boom): its rigid axial inertia and axial weight on the turret height, kept in the chassis's mass and stiffness (the held N_root corrects them by the drives' part)">
      <Real unit="kg" start="0" min="0" max="1e5"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="S_root" valueReference="4" causality="input" variability="continuous"
      description="First moment of the boom's mass about its root (the boom FMU's S_root); used only with boom_inertia_on_chassis">
      <Real unit="kg.m" start="0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="J_root" valueReference="5" causality="input" variability="continuous"
      description="Second moment of the boom's mass about its root (the boom FMU's J_root); used only with boom_inertia_on_chassis">
      <Real unit="kg.m2" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="a_base" valueReference="10" causality="output" variability="continuous" initial="calculated"
      description="Acceleration of the turret along the boom's +u, z'' + turret_offset phi'' (first order in phi): the boom FMU's a_base">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="omega_base" valueReference="11" causality="output" variability="continuous" initial="calculated"
      description="Roll rate phi' of the chassis, positive lifting the boom side (the boom's tip rising): the boom FMU's omega_base">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="alpha_base" valueReference="12" causality="output" variability="continuous" initial="calculated"
      description="Roll acceleration phi'' of the chassis: the boom FMU's alpha_base">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="phi" valueReference="13" causality="output" variability="continuous" initial="calculated"
      description="Roll of the chassis about its centre of mass from its equilibrium without the boom, positive lifting the boom side">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="z" valueReference="14" causality="output" variability="continuous" initial="calculated"
      description="Heave of the chassis's centre of mass from its equilibrium without the boom, positive up">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="W_far" valueReference="15" causality="output" variability="continuous" initial="calculated"
      description="Wheel load on the far side (away from the boom), y = -half_track: half the chassis's weight plus what its spring and damper carry">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="W_boom" valueReference="16" causality="output" variability="continuous" initial="calculated"
      description="Wheel load on the boom side, y = +half_track">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="W_min" valueReference="17" causality="output" variability="continuous" initial="calculated"
      description="The smaller of W_far and W_boom: the overturning margin (a wheel lifts at 0)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="lift_off" valueReference="18" causality="output" variability="discrete" initial="calculated"
      description="W_min &lt; 0: a wheel would lift off, where the linear model ends (the run goes on; logEvents says when)">
      <Boolean/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="chassis_mass" valueReference="100" causality="parameter" variability="fixed" initial="exact"
      description="Mass of everything but the boom (chassis, turret, counterweight)">
      <Real unit="kg" start="26000" min="1000" max="1e6"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="roll_inertia" valueReference="101" causality="parameter" variability="fixed" initial="exact"
      description="Roll inertia of the chassis about its centre of mass">
      <Real unit="kg.m2" start="33000" min="100" max="1e7"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="half_track" valueReference="102" causality="parameter" variability="fixed" initial="exact"
      description="Lateral position b of the suspension either side of the centre of mass (track 2 b)">
      <Real unit="m" start="1.25" min="0.2" max="5"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="spring" valueReference="103" causality="parameter" variability="fixed" initial="exact"
      description="Suspension stiffness k of each side, all axles and tyres together">
      <Real unit="N/m" start="1.2e6" min="1e3" max="1e9"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="damper" valueReference="104" causality="parameter" variability="fixed" initial="exact"
      description="Suspension damping c of each side">
      <Real unit="N.s/m" start="4e4" min="0" max="1e8"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="turret_height" valueReference="105" causality="parameter" variability="fixed" initial="exact"
      description="Height h of the boom's root above the centre of mass">
      <Real unit="m" start="1.2" min="0" max="10"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="turret_offset" valueReference="106" causality="parameter" variability="fixed" initial="exact"
      description="Offset e of the boom's root from the centre of mass towards the boom side">
      <Real unit="m" start="0.5" min="-5" max="5"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="g" valueReference="107" causality="parameter" variability="fixed" initial="exact"
      description="Gravitational acceleration (the boom FMU's g)">
      <Real unit="m/s2" start="9.81" min="0" max="100"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="boom_inertia_on_chassis" valueReference="108" causality="parameter" variability="fixed" initial="exact"
      description="The chassis carries the boom's rigid inertia (from m_boom, S_root, J_root) in its mass matrix and takes from F_root, M_root only the rest, with the base motion it gave over the last step (the harness's rigid-on-chassis coupling); false: F_root, M_root as they are (direct)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="N_root" valueReference="6" causality="input" variability="continuous"
      description="Axial force of the boom on the turret (the boom FMU's N_root), positive along the boom's -x, i.e. the chassis's -y with the boom sideways; acts at turret_height; its rigid part at the motion given over the last step is in the mass and stiffness from m_boom, the rest (the drives') acts held">
      <Real unit="N" start="0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="ax_base" valueReference="19" causality="output" variability="continuous" initial="calculated"
      description="Acceleration of the boom's root along the boom's +x (the chassis's +y), -turret_height phi'' (first order in phi): the boom FMU's ax_base">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="theta_base" valueReference="20" causality="output" variability="continuous" initial="calculated"
      description="Pitch of the boom's axis over the horizontal, phi with the boom sideways (tip up positive): the boom FMU's theta_base">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="start_loads" valueReference="109" causality="parameter" variability="fixed" initial="exact"
      description="Where the loads of the start equilibrium come from: 0, the inputs F_root, M_root, m_boom when initialization ends (a master that sets the boom's loads there); 1, the parameters start_F_root, start_M_root, start_m_boom (a master that leaves the connections at 0 until the first step, as fmpy's SSP master does)">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="start_F_root" valueReference="110" causality="parameter" variability="fixed" initial="exact"
      description="With start_loads = 1: the boom's F_root at the start (its static equilibrium), for the start equilibrium">
      <Real unit="N" start="0" min="-1e7" max="1e7"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="start_M_root" valueReference="111" causality="parameter" variability="fixed" initial="exact"
      description="With start_loads = 1: the boom's M_root at the start, for the start equilibrium">
      <Real unit="N.m" start="0" min="-1e8" max="1e8"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="start_m_boom" valueReference="112" causality="parameter" variability="fixed" initial="exact"
      description="With start_loads = 1: the boom's m_boom at the start, for the start equilibrium's roll stiffness">
      <Real unit="kg" start="0" min="0" max="1e5"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <!-- The accelerations answer the loads at once: a_base and alpha_base
         depend directly on the inputs (a master reads them after setting the
         boom's loads, then sets them on the boom, which has no direct
         feedthrough). The roll, the heave, the roll rate and the wheel loads
         are the chassis's state: they change only in fmi2DoStep. -->
    <Outputs>
      <Unknown index="6" dependencies="1 2 3 4 5 24"/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies="1 2 3 4 5 24"/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="25" dependencies="1 2 3 4 5 24"/>
      <Unknown index="26" dependencies=""/>
    </Outputs>
    <!-- At initialization the chassis rests in its static equilibrium under
         the inputs it has then (or the start_* parameters), so every output
         depends on the inputs and the parameters. -->
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
