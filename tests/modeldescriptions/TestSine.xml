<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TestSine" guid="{b257fe6d-deef-488f-a427-14e8d744264e}" description="Test block: the source y(t) = amplitude sin(2 pi frequency t), evaluated at each communication point." author="armc-fmi" version="0.1.0" generationTool="armc-fmi packager" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TestSine" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusWarning"/>
    <Category name="logStatusDiscard"/>
    <Category name="logStatusError"/>
    <Category name="logStatusFatal"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="y" valueReference="0" causality="output" variability="continuous" initial="calculated" description="amplitude sin(2 pi frequency t)"><Real/></ScalarVariable>
    <ScalarVariable name="amplitude" valueReference="1" causality="parameter" variability="tunable" initial="exact" description="Amplitude"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="frequency" valueReference="2" causality="parameter" variability="tunable" initial="exact" description="Frequency (Hz)"><Real start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1" dependencies=""/></Outputs>
    <InitialUnknowns><Unknown index="1" dependencies="2 3"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
