<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="PhantomPlant"
  guid="{a7f210eb-73e9-47af-9e48-e276d56aad83}"
  description="PHANToM Premium 1.5A test-bed robot: three decoupled axes, each the experimental transfer function of Bebek (2008) Appendix B (B.1-B.3) from joint torque to axis position, discretised exactly by zero-order hold."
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
    <ScalarVariable name="position1" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Axis 1 position y_1 = G_1(s) tau_1">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="position2" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Axis 2 position y_2 = G_2(s) tau_2">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="position3" valueReference="5" causality="output" variability="continuous" initial="calculated" description="Axis 3 position y_3 = G_3(s) tau_3">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="velocity1" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Axis 1 velocity dy_1/dt = s G_1(s) tau_1">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="velocity2" valueReference="7" causality="output" variability="continuous" initial="calculated" description="Axis 2 velocity dy_2/dt = s G_2(s) tau_2">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="velocity3" valueReference="8" causality="output" variability="continuous" initial="calculated" description="Axis 3 velocity dy_3/dt = s G_3(s) tau_3">
      <Real unit="mm/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="internalStep" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="Internal sampling period of the exact zero-order-hold discretisation; every communication step must be an integer multiple of it (the dissertation's controller runs at 0.5 ms, section 5.1)">
      <Real unit="s" start="0.0005" min="1e-05" max="0.01"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="initialPosition1" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Axis 1 position at the start time (the robot rests there with zero velocity)">
      <Real unit="mm" start="0" min="-1000" max="1000"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="initialPosition2" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Axis 2 position at the start time (the robot rests there with zero velocity)">
      <Real unit="mm" start="0" min="-1000" max="1000"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="initialPosition3" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Axis 3 position at the start time (the robot rests there with zero velocity)">
      <Real unit="mm" start="0" min="-1000" max="1000"/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="11"/>
      <Unknown index="5" dependencies="12"/>
      <Unknown index="6" dependencies="13"/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
