<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="PhantomPlant"
  guid="{a7f210eb-73e9-47af-9e48-e276d56aad83}"
  description="PHANToM Premium 1.5A test-bed robot of Bebek (2008) 5.1, joint torque per axis to tip position per axis. model=linear: three decoupled axes, the experimental transfer functions of Appendix B (B.1-B.3), discretised exactly by zero-order hold for any step. model=rigid_body: the arm M(q)q&apos;&apos; + C(q,q&apos;)q&apos; + N(q) = tau - tau_friction (5.1) with the published link parameters, a tip payload and Coulomb friction, RK4 sub-steps. Optional torque saturation and encoder quantisation in both."
  author="armc-fmi"
  version="0.1.0"
  generationTool="armc-fmi packager"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="PhantomPlant"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="mm"><BaseUnit m="1" factor="0.001"/></Unit>
    <Unit name="mm/s"><BaseUnit m="1" s="-1" factor="0.001"/></Unit>
    <Unit name="N.mm"><BaseUnit kg="1" m="2" s="-2" factor="0.001"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instance life cycle, initialisation and parameter changes"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error: the call, the variable, the value and the state"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="Every message of every category"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.0005"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="torque1" valueReference="0" causality="input" variability="continuous" description="Axis 1 joint torque tau_1 (input of G_1, eq. B.1)">
      <Real unit="N.mm" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="torque2" valueReference="1" causality="input" variability="continuous" description="Axis 2 joint torque tau_2 (input of G_2, eq. B.2)">
      <Real unit="N.mm" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="torque3" valueReference="2" causality="input" variability="continuous" description="Axis 3 joint torque tau_3 (input of G_3, eq. B.3)">
      <Real unit="N.mm" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="position1" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Axis 1 tip position, as measured (linear: y_1 = G_1(s) tau_1; rigid_body: the forward kinematics of the joint angles; both to the encoder count if encoderQuantization)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="position2" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Axis 2 tip position, as measured (linear: y_2 = G_2(s) tau_2; rigid_body: the forward kinematics of the joint angles; both to the encoder count if encoderQuantization)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="position3" valueReference="5" causality="output" variability="continuous" initial="calculated" description="Axis 3 tip position, as measured (linear: y_3 = G_3(s) tau_3; rigid_body: the forward kinematics of the joint angles; both to the encoder count if encoderQuantization)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="velocity1" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Axis 1 tip velocity (linear: s G_1(s) tau_1; rigid_body: J(q) q'), unquantised">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="velocity2" valueReference="7" causality="output" variability="continuous" initial="calculated" description="Axis 2 tip velocity (linear: s G_2(s) tau_2; rigid_body: J(q) q'), unquantised">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="velocity3" valueReference="8" causality="output" variability="continuous" initial="calculated" description="Axis 3 tip velocity (linear: s G_3(s) tau_3; rigid_body: J(q) q'), unquantised">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="internalStep" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="linear: the step of the zero-order-hold discretisation (a communication step that is a whole number of it loops its matrices; any other step gets the exact matrices of its own length, cached). rigid_body: the largest Runge-Kutta sub-step. The dissertation's controller runs at 0.5 ms (section 5.1)">
      <Real unit="s" start="0.0005" min="1e-05" max="0.01"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="initialPosition1" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Axis 1 tip position at the start time (the robot rests there with zero velocity; rigid_body: reached by inverse kinematics from the zero configuration)">
      <Real unit="mm" start="0" min="-1000" max="1000"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="initialPosition2" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Axis 2 tip position at the start time (the robot rests there with zero velocity; rigid_body: reached by inverse kinematics from the zero configuration)">
      <Real unit="mm" start="0" min="-1000" max="1000"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="initialPosition3" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Axis 3 tip position at the start time (the robot rests there with zero velocity; rigid_body: reached by inverse kinematics from the zero configuration)">
      <Real unit="mm" start="0" min="-1000" max="1000"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="payloadMass" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="rigid_body: point mass at the tip (Table A.2 of the dissertation used 6.519 g)">
      <Real unit="kg" start="0" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="coulombFriction1" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="rigid_body: Coulomb friction level of joint 1 (joint torque; it holds the joint until the other torques exceed it)">
      <Real unit="N.mm" start="10" min="0" max="1000"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="coulombFriction2" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="rigid_body: Coulomb friction level of joint 2 (joint torque; it holds the joint until the other torques exceed it)">
      <Real unit="N.mm" start="10" min="0" max="1000"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="coulombFriction3" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="rigid_body: Coulomb friction level of joint 3 (joint torque; it holds the joint until the other torques exceed it)">
      <Real unit="N.mm" start="10" min="0" max="1000"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="torqueLimit1" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="Axis 1 torque limit in input units, applied when torqueSaturation (the motors' peak joint torque of about 1.7 N.m)">
      <Real unit="N.mm" start="1700" min="0" max="100000"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="torqueLimit2" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="Axis 2 torque limit in input units, applied when torqueSaturation (the motors' peak joint torque of about 1.4 N.m)">
      <Real unit="N.mm" start="1400" min="0" max="100000"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="torqueLimit3" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="Axis 3 torque limit in input units, applied when torqueSaturation (the motors' peak joint torque of about 1.4 N.m)">
      <Real unit="N.mm" start="1400" min="0" max="100000"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="gravity" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="rigid_body: gravitational acceleration, acting along -y (axis 2) of the zero configuration">
      <Real unit="m/s2" start="9.81" min="0" max="100"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="jointAngle1" valueReference="21" causality="output" variability="continuous" initial="calculated" description="Joint 1 angle as its encoder reads it (to the count if encoderQuantization; 4096 counts per motor revolution through the capstan ratio). linear: the angle axis 1's position implies at the zero configuration">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="jointAngle2" valueReference="22" causality="output" variability="continuous" initial="calculated" description="Joint 2 angle as its encoder reads it (to the count if encoderQuantization; 4096 counts per motor revolution through the capstan ratio). linear: the angle axis 2's position implies at the zero configuration">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="jointAngle3" valueReference="23" causality="output" variability="continuous" initial="calculated" description="Joint 3 angle as its encoder reads it (to the count if encoderQuantization; 4096 counts per motor revolution through the capstan ratio). linear: the angle axis 3's position implies at the zero configuration">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="model" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="Plant model: linear (the transfer functions B.1-B.3) or rigid_body (the arm of eq. 5.1)">
      <String start="linear"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="torqueUnit" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="rigid_body: what a torque input of 1 N.mm means. identified: the input unit of B.1-B.3, kappa_i N.mm of joint torque (kappa = 4.35, 4.69, 5.73, so that both modes agree near the zero configuration); joint: 1 N.mm of joint torque">
      <String start="identified"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="encoderQuantization" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="Quantise measured positions and joint angles to the encoder count (about 0.025, 0.030 and 0.023 mm at the tip)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="torqueSaturation" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Clip each torque input to its torqueLimit">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
