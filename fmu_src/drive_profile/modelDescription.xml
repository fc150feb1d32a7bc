<?xml version="1.0" encoding="UTF-8"?>
<!-- The one source of the drive-profile FMU's interface: the build generates
     its value references (build/drive_profile/generated/value_refs.h) from
     this file. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="DriveProfile"
  guid="{3f6b2a90-7c1e-4d55-9e08-b4a1c2d7e613}"
  description="The drive speeds v_P, v_B of the telescopic boom as a table of up to 8 points whose times and speeds are parameters: linear between the points, held before the first and after the last. The source of the drives in the inspection vehicle's SSP, where a parameter set holds each run's table."
  version="1.0.0"
  generationTool="TelescopicBeam CMake build"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="DriveProfile"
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
      <File name="drive_table.cpp"/>
    </SourceFiles>
  </CoSimulation>

  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error: the call, the variable, its value and the allowed range"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logEvents" description="FMU state save/restore"/>
    <Category name="logAll" description="Every fmi2 call with its arguments"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>

  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="v_P" valueReference="1" causality="output" variability="continuous" initial="calculated"
      description="Speed of the moving mass relative to the beam it is on at the current time: the boom FMU's v_P">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="v_B" valueReference="2" causality="output" variability="continuous" initial="calculated"
      description="Extension speed of the telescopic beam at the current time: the boom FMU's v_B">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="n_points" valueReference="100" causality="parameter" variability="fixed" initial="exact"
      description="Number of table points in use, time_1 ... time_n_points (the rest are ignored)">
      <Integer start="1" min="1" max="8"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="time_1" valueReference="101" causality="parameter" variability="fixed" initial="exact"
      description="Time of point 1; the times of the points in use must increase">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="v_P_1" valueReference="102" causality="parameter" variability="fixed" initial="exact"
      description="v_P at point 1">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="v_B_1" valueReference="103" causality="parameter" variability="fixed" initial="exact"
      description="v_B at point 1">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="time_2" valueReference="104" causality="parameter" variability="fixed" initial="exact"
      description="Time of point 2; the times of the points in use must increase">
      <Real unit="s" start="1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="v_P_2" valueReference="105" causality="parameter" variability="fixed" initial="exact"
      description="v_P at point 2">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="v_B_2" valueReference="106" causality="parameter" variability="fixed" initial="exact"
      description="v_B at point 2">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="time_3" valueReference="107" causality="parameter" variability="fixed" initial="exact"
      description="Time of point 3; the times of the points in use must increase">
      <Real unit="s" start="2"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="v_P_3" valueReference="108" causality="parameter" variability="fixed" initial="exact"
      description="v_P at point 3">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="v_B_3" valueReference="109" causality="parameter" variability="fixed" initial="exact"
      description="v_B at point 3">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="time_4" valueReference="110" causality="parameter" variability="fixed" initial="exact"
      description="Time of point 4; the times of the points in use must increase">
      <Real unit="s" start="3"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="v_P_4" valueReference="111" causality="parameter" variability="fixed" initial="exact"
      description="v_P at point 4">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="v_B_4" valueReference="112" causality="parameter" variability="fixed" initial="exact"
      description="v_B at point 4">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="time_5" valueReference="113" causality="parameter" variability="fixed" initial="exact"
      description="Time of point 5; the times of the points in use must increase">
      <Real unit="s" start="4"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="v_P_5" valueReference="114" causality="parameter" variability="fixed" initial="exact"
      description="v_P at point 5">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="v_B_5" valueReference="115" causality="parameter" variability="fixed" initial="exact"
      description="v_B at point 5">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="time_6" valueReference="116" causality="parameter" variability="fixed" initial="exact"
      description="Time of point 6; the times of the points in use must increase">
      <Real unit="s" start="5"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="v_P_6" valueReference="117" causality="parameter" variability="fixed" initial="exact"
      description="v_P at point 6">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="v_B_6" valueReference="118" causality="parameter" variability="fixed" initial="exact"
      description="v_B at point 6">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="time_7" valueReference="119" causality="parameter" variability="fixed" initial="exact"
      description="Time of point 7; the times of the points in use must increase">
      <Real unit="s" start="6"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="v_P_7" valueReference="120" causality="parameter" variability="fixed" initial="exact"
      description="v_P at point 7">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="v_B_7" valueReference="121" causality="parameter" variability="fixed" initial="exact"
      description="v_B at point 7">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="time_8" valueReference="122" causality="parameter" variability="fixed" initial="exact"
      description="Time of point 8; the times of the points in use must increase">
      <Real unit="s" start="7"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="v_P_8" valueReference="123" causality="parameter" variability="fixed" initial="exact"
      description="v_P at point 8">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="v_B_8" valueReference="124" causality="parameter" variability="fixed" initial="exact"
      description="v_B at point 8">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <!-- The speeds are functions of time and the table alone: no inputs. -->
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
