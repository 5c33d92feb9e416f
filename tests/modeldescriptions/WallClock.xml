<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="WallClock" guid="{d216eb29-ef47-4b84-ac06-efc14997fe80}" description="Test block for real-time masters: at each fmi2DoStep, how late the wall clock (monotonic) is against the simulated time, both counted from the first step (simulated seconds divided by realTimeFactor). Any master's real-time mode is measured the same way from outside." author="armc-fmi" version="0.1.0" generationTool="armc-fmi packager" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="WallClock" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="false" canSerializeFMUstate="false" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusWarning"/>
    <Category name="logStatusDiscard"/>
    <Category name="logStatusError"/>
    <Category name="logStatusFatal"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.0005"/>
  <ModelVariables>
    <ScalarVariable name="lateness" valueReference="0" causality="output" variability="continuous" initial="calculated" description="At the latest fmi2DoStep's call: wall-clock seconds since the first step's call minus simulated seconds since its communication point (divided by realTimeFactor); 0 before the first step"><Real unit="s"/></ScalarVariable>
    <ScalarVariable name="wallTime" valueReference="1" causality="output" variability="continuous" initial="calculated" description="Wall-clock seconds from the first fmi2DoStep's call to the latest's"><Real unit="s"/></ScalarVariable>
    <ScalarVariable name="realTimeFactor" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Simulated seconds per wall-clock second the master is asked to keep"><Real start="1" min="1e-06"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1" dependencies=""/><Unknown index="2" dependencies=""/></Outputs>
    <InitialUnknowns><Unknown index="1" dependencies=""/><Unknown index="2" dependencies=""/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
