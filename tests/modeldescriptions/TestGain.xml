<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TestGain" guid="{67df4464-d727-43f2-82ca-618967290673}" description="Test block: y = k u with direct feedthrough; a step starting at or after failAt (when failAt is not negative) fails as failMode says: with fmi2Error, fmi2Discard or fmi2Fatal, or by never returning." author="armc-fmi" version="0.1.0" generationTool="armc-fmi packager" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TestGain" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous" description="Input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous" initial="calculated" description="Output k u"><Real/></ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="tunable" initial="exact" description="Gain"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="failAt" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="Time (s) from which every step fails; negative: never"><Real start="-1"/></ScalarVariable>
    <ScalarVariable name="failMode" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="How a step from failAt on fails: 0 fmi2Error, 1 fmi2Discard, 2 fmi2Fatal, 3 it never returns (a hung FMU, for the master's time limit), 4 a segmentation fault, 5 abort(), 6 exit(3) (the host process dies: armc run --isolate)"><Integer start="0" min="0" max="6"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies="1"/></Outputs>
    <InitialUnknowns><Unknown index="2" dependencies="1 3"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
