<?xml version="1.0" encoding="UTF-8"?>
<!-- The one source of the FMU's interface: the build generates the value
     references (build/telescopic_beam/generated/value_refs.h) from this file. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="TelescopicBeam"
  guid="{8fba75e9-aa95-47c4-8265-4bf12f487d86}"
  description="Telescopic Euler-Bernoulli boom of 2 to 4 stages (constant beam + axially moving telescopic beams, synchronous telescoping) under a moving mass; modal Galerkin with a time-dependent stepped-beam basis, Newmark average acceleration. u is positive upward."
  version="1.0.0"
  generationTool="TelescopicBeam CMake build"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="TelescopicBeam"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <!-- sources/ of the FMU, flat, with Eigen's headers in sources/Eigen: every
         .cpp the binary is built from (the build refuses a list that differs).
         fmi2_functions.cpp comes first: it stops a pre-C++17 compiler with an
         #error that says so. -->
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
      <File name="axial_load.cpp"/>
      <File name="basis_source.cpp"/>
      <File name="beam_model.cpp"/>
      <File name="fundamental_frequency.cpp"/>
      <File name="kinematics.cpp"/>
      <File name="length_table.cpp"/>
      <File name="modal_basis.cpp"/>
      <File name="modal_matrices.cpp"/>
      <File name="mode_shape.cpp"/>
      <File name="newmark.cpp"/>
      <File name="parameters.cpp"/>
      <File name="quadrature.cpp"/>
      <File name="step_terms.cpp"/>
      <File name="stepped_modes.cpp"/>
      <File name="table_cache.cpp"/>
    </SourceFiles>
  </CoSimulation>

  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg/m"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="N.m2"><BaseUnit kg="1" m="3" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="kg.m"><BaseUnit kg="1" m="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error: the call, the variable, its value and the allowed range"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning, e.g. input derivatives of an order the FMU ignores"/>
    <Category name="logEvents" description="Model events: end stops, the mass crossing the joint x = L1, the impulse m_P v_B when the mass crosses it with the telescopic beam moving, the base turning faster than the small-angle model assumes, theta_base beyond a quarter turn, FMU state save/restore"/>
    <Category name="logAll" description="Every fmi2 call with its arguments"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.01"/>

  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="v_P" valueReference="1" causality="input" variability="continuous"
      description="Velocity of the moving mass relative to the beam it is on (ground speed v_P on the constant beam, v_P + v_B on the telescopic beam)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="v_B" valueReference="2" causality="input" variability="continuous"
      description="Extension velocity of the telescopic beam, dL2e/dt (negative retracts)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="u_tip" valueReference="10" causality="output" variability="continuous" initial="calculated"
      description="Transverse displacement at the tip x = L1 + L2e, positive upward">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="v_tip" valueReference="11" causality="output" variability="continuous" initial="calculated"
      description="Total time derivative of u at the tip, a material point moving at v_B">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="a_tip" valueReference="12" causality="output" variability="continuous" initial="calculated"
      description="Second total time derivative of u at the tip">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="u_static" valueReference="13" causality="output" variability="continuous" initial="calculated"
      description="Static tip deflection of the current configuration (L2e, x_P)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="u_dyn" valueReference="14" causality="output" variability="continuous" initial="calculated"
      description="Vibration at the tip: u_tip - u_static">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="u_P" valueReference="15" causality="output" variability="continuous" initial="calculated"
      description="Transverse displacement under the moving mass, u(x_P)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="x_P" valueReference="16" causality="output" variability="continuous" initial="calculated"
      description="Ground position of the moving mass, measured from the clamped root">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="L2e" valueReference="17" causality="output" variability="continuous" initial="calculated"
      description="Exposed length of the telescopic beam">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="L_tip" valueReference="18" causality="output" variability="continuous" initial="calculated"
      description="Tip position X_N: L1 + L2e with two stages, L1 + L2e + L3e (+ L4e) with more">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="f1" valueReference="19" causality="output" variability="continuous" initial="calculated"
      description="Lowest natural frequency of the current configuration, with every lumped hidden part m_e,k and m_P">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="on_telescopic" valueReference="20" causality="output" variability="discrete" initial="calculated"
      description="True while the mass is on the telescopic beam (x_P &gt; L1)">
      <Boolean/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="at_end_stop" valueReference="21" causality="output" variability="discrete" initial="calculated"
      description="True while a drive is held at an end stop (L2e at L2e_min or L2e_max, or the mass at an end of the boom)">
      <Boolean/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="L1" valueReference="100" causality="parameter" variability="fixed" initial="exact"
      description="Length of the constant beam">
      <Real unit="m" start="10.7"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="L2" valueReference="101" causality="parameter" variability="fixed" initial="exact"
      description="Length of the telescopic beam">
      <Real unit="m" start="10.7"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="rhoA1" valueReference="102" causality="parameter" variability="fixed" initial="exact"
      description="Mass per length of the constant beam">
      <Real unit="kg/m" start="85"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="rhoA2" valueReference="103" causality="parameter" variability="fixed" initial="exact"
      description="Mass per length of the telescopic beam">
      <Real unit="kg/m" start="46"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="EI1" valueReference="104" causality="parameter" variability="fixed" initial="exact"
      description="Bending stiffness of the constant beam (the paper prints 35 MPa; 35 MN m2 is the reading that gives a boom of about 1 Hz)">
      <Real unit="N.m2" start="3.5e7"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="EI2" valueReference="105" causality="parameter" variability="fixed" initial="exact"
      description="Bending stiffness of the telescopic beam">
      <Real unit="N.m2" start="3.5e7"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="m_P" valueReference="106" causality="parameter" variability="fixed" initial="exact"
      description="Moving mass">
      <Real unit="kg" start="400"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="g" valueReference="107" causality="parameter" variability="fixed" initial="exact"
      description="Gravitational acceleration, pulling u negative">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="L_max" valueReference="108" causality="parameter" variability="fixed" initial="exact"
      description="Limit of the total length L1 + L2e">
      <Real unit="m" start="20"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="L2e_min" valueReference="109" causality="parameter" variability="fixed" initial="exact"
      description="Retraction stop of the exposed length (the extension stop is L2e_max = min(L2, L_max - L1) with two stages; with more, the first limit of any stage stops the extension)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="L2e0" valueReference="110" causality="parameter" variability="fixed" initial="exact"
      description="Initial exposed length (8.3 m puts the tip at 19 m)">
      <Real unit="m" start="8.3"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="xP0" valueReference="111" causality="parameter" variability="fixed" initial="exact"
      description="Initial ground position of the mass, 0 &lt;= xP0 &lt;= the start tip (L1 + L2e0 with two stages)">
      <Real unit="m" start="2"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="dt" valueReference="112" causality="parameter" variability="fixed" initial="exact"
      description="Internal Newmark step; a communication step is covered by whole steps, the last one shortened">
      <Real unit="s" start="0.0005"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="zeta" valueReference="113" causality="parameter" variability="fixed" initial="exact"
      description="Modal damping ratio (0 as in the paper)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="n_modes" valueReference="120" causality="parameter" variability="fixed" initial="exact"
      description="Number of stepped-beam eigenfunctions in the Galerkin basis">
      <Integer start="9" min="1" max="16"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="formulation" valueReference="121" causality="parameter" variability="fixed" initial="exact"
      description="1: consistent projection of the equation of motion (default); 2: the paper's printed matrices (4 v_B terms, v + v_B on the telescopic beam)">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="initial_state" valueReference="122" causality="parameter" variability="fixed" initial="exact"
      description="1: static equilibrium of the initial configuration (default); 2: undeformed, at rest">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="tabulate" valueReference="130" causality="parameter" variability="fixed" initial="exact"
      description="Interpolate what depends on L2e alone from a table built at initialization (false: evaluate directly)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- The coupling to a vehicle (the base's motion in, its loads out) is
         appended so that the indices above stay as they were. The boom's x-u
         plane is fixed to the base at the root; u, v_P, v_B stay relative to it. -->
    <!-- index 33 -->
    <ScalarVariable name="a_base" valueReference="3" causality="input" variability="continuous"
      description="Acceleration of the base at the root along +u (the motion, not an accelerometer reading: gravity is added by the model)">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="omega_base" valueReference="4" causality="input" variability="continuous"
      description="Pitch rate of the base, positive when the tip rises (from +x towards +u); small angles">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="alpha_base" valueReference="5" causality="input" variability="continuous"
      description="Angular acceleration of the base's pitch, positive when the tip rises">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="F_root" valueReference="22" causality="output" variability="continuous" initial="calculated"
      description="Transverse force of the boom on the base at the root, positive along -u (the weight at rest), by force summation over the real mass distribution">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="M_root" valueReference="23" causality="output" variability="continuous" initial="calculated"
      description="Moment of the boom on the base about the root, positive tip-down (the weight's moment at rest)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="m_boom" valueReference="24" causality="output" variability="continuous" initial="calculated"
      description="Mass of the boom and the moving mass: rhoA1 L1 + rhoA2 L2 + m_P">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="S_root" valueReference="25" causality="output" variability="continuous" initial="calculated"
      description="First moment of that mass about the root (undeformed, overlap where it is)">
      <Real unit="kg.m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="J_root" valueReference="26" causality="output" variability="continuous" initial="calculated"
      description="Second moment of that mass about the root (the rigid pitch inertia)">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- The axial part of the wrench at the root and the drive forces
         (rigid-body momentum balances along x), appended like the coupling. -->
    <!-- index 41 -->
    <ScalarVariable name="ax_base" valueReference="6" causality="input" variability="continuous"
      description="Acceleration of the base at the root along +x, the boom's axis (the motion: gravity's axial component is added by the model)">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="theta_base" valueReference="7" causality="input" variability="continuous"
      description="Pitch angle of the base, the boom's axis above the horizontal (tip up positive); used only for gravity's axial component g sin(theta_base), the transverse gravity stays g">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="N_root" valueReference="27" causality="output" variability="continuous" initial="calculated"
      description="Axial force of the boom on the base at the root, positive along -x (tip up, the weight pushes the turret back), by the boom's axial momentum balance; the mean over the last communication step, so that a master holding it passes on the step's impulse">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="F_drive_P" valueReference="28" causality="output" variability="continuous" initial="calculated"
      description="Force of the trolley's drive on the moving mass along +x (the step of its ground speed at the joint, an impulse, left out); the mean over the last communication step">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="F_drive_B" valueReference="29" causality="output" variability="continuous" initial="calculated"
      description="Force of the extension drive on the telescopic beam along +x, including the mass's drive force while the mass rides on it; the mean over the last communication step">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- More stages (docs/model.md#more-stages), appended so that the indices
         above stay as they were: stage k slides out of stage k - 1, all at
         the one rate v_B (synchronous telescoping). The parameters of a stage
         beyond n_stages are accepted and ignored. -->
    <!-- index 46 -->
    <ScalarVariable name="n_stages" valueReference="123" causality="parameter" variability="fixed" initial="exact"
      description="Number of stages: the constant beam and n_stages - 1 telescopic beams">
      <Integer start="2" min="2" max="4"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="L3" valueReference="140" causality="parameter" variability="fixed" initial="exact"
      description="Length of stage 3 (n_stages &gt;= 3)">
      <Real unit="m" start="6.9"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="rhoA3" valueReference="141" causality="parameter" variability="fixed" initial="exact"
      description="Mass per length of stage 3">
      <Real unit="kg/m" start="35"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="EI3" valueReference="142" causality="parameter" variability="fixed" initial="exact"
      description="Bending stiffness of stage 3">
      <Real unit="N.m2" start="1.3e7"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="L3e0" valueReference="143" causality="parameter" variability="fixed" initial="exact"
      description="Initial exposed length of stage 3: L3e - L2e stays L3e0 - L2e0">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="L3e_min" valueReference="144" causality="parameter" variability="fixed" initial="exact"
      description="Retraction stop of stage 3's exposed length">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="L4" valueReference="150" causality="parameter" variability="fixed" initial="exact"
      description="Length of stage 4 (n_stages &gt;= 4)">
      <Real unit="m" start="6"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="rhoA4" valueReference="151" causality="parameter" variability="fixed" initial="exact"
      description="Mass per length of stage 4">
      <Real unit="kg/m" start="25"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="EI4" valueReference="152" causality="parameter" variability="fixed" initial="exact"
      description="Bending stiffness of stage 4">
      <Real unit="N.m2" start="8e6"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="L4e0" valueReference="153" causality="parameter" variability="fixed" initial="exact"
      description="Initial exposed length of stage 4: L4e - L2e stays L4e0 - L2e0">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="L4e_min" valueReference="154" causality="parameter" variability="fixed" initial="exact"
      description="Retraction stop of stage 4's exposed length">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="L3e" valueReference="30" causality="output" variability="continuous" initial="calculated"
      description="Exposed length of stage 3 (0 with fewer than 3 stages)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="L4e" valueReference="31" causality="output" variability="continuous" initial="calculated"
      description="Exposed length of stage 4 (0 with fewer than 4 stages)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="stage_P" valueReference="32" causality="output" variability="discrete" initial="calculated"
      description="The stage the mass is on: 1 the constant beam, k the stage k (a mass on a joint is on the inner stage)">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <!-- Co-simulation outputs change only in fmi2DoStep: no direct feedthrough from the inputs.
         The outputs at a communication point reflect the inputs (and input
         derivatives) that drove the step ending there, none set after it:
         F_root and M_root hold m_boom (g + a_base) and the other rigid terms
         of the a_base, omega_base, alpha_base applied at that time; N_root,
         F_drive_P and F_drive_B are the means over the step (over the internal
         steps since the last intermediate update in FMI 3.0) of the axial
         balances, each internal step with its drive accelerations and the
         ax_base, theta_base, omega_base applied at its end. -->
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
    </Outputs>
    <!-- At initialization the outputs depend on the parameters and, through the drives already at speed and the
         base's motion at the start (static equilibrium under g + A), on the inputs. The rigid inertia depends
         on the geometry and masses alone: L1, L2, rhoA1, rhoA2, m_P, n_stages, L3, rhoA3, L4, rhoA4 and, for S_root
         and J_root, L2e0, xP0, L3e0, L4e0. -->
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38" dependencies="15 16 17 18 21 46 47 48 52 53"/>
      <Unknown index="39" dependencies="15 16 17 18 21 25 26 46 47 48 50 52 53 55"/>
      <Unknown index="40" dependencies="15 16 17 18 21 25 26 46 47 48 50 52 53 55"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
