<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ReferenceEstimator"
  guid="{34e39857-72bb-43b3-b3ea-98acdbe13648}"
  description="Prediction of the heart's motion over the control horizon (Bebek 2008 chapter 4): online complementary filtering into breathing and heartbeat (sections 3.2, 5.1), then the heartbeat over the next T samples from the past cycle at a constant period (4.1)-(4.3), at the ECG-measured period (4.4), from an R-aligned beat template with a Kalman update (ours), or the exact future (baseline)."
  author="armc-fmi"
  version="0.1.0"
  generationTool="armc-fmi packager"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="ReferenceEstimator"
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
    <Unit name="mm2"><BaseUnit m="2" factor="1e-06"/></Unit>
    <Unit name="mm2/s2"><BaseUnit m="2" s="-2" factor="1e-06"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="dB"><BaseUnit/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instance life cycle, initialisation and parameter changes"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error: the call, the variable, the value and the state"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="Every message of every category"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.0005"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="positionX" valueReference="0" causality="input" variability="continuous" description="Measured POI position x (mm), sampled at sampleRate: each sample inside a communication step takes the input held over the step">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="positionY" valueReference="1" causality="input" variability="continuous" description="Measured POI position y (mm), sampled at sampleRate: each sample inside a communication step takes the input held over the step">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="positionZ" valueReference="2" causality="input" variability="continuous" description="Measured POI position z (mm), sampled at sampleRate: each sample inside a communication step takes the input held over the step">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="heartPeriod" valueReference="3" causality="input" variability="continuous" description="EcgDetector heartPeriod: the mean of its QRS, T and P periods (s; -1 while unknown), used by the ecg mode (section 4.4)">
      <Real unit="s" start="-1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="rPeakTime" valueReference="4" causality="input" variability="continuous" description="EcgDetector rPeakTime: master time of its last R peak (s; -1 none), used by the adaptive mode to align beats">
      <Real unit="s" start="-1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="ecgConfidence" valueReference="5" causality="input" variability="continuous" description="EcgDetector confidence (0-1); 1 when not connected">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="previewX1" valueReference="6" causality="input" variability="continuous" description="exact mode: HeartMotion previewX1, the true position x 1 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="previewX2" valueReference="7" causality="input" variability="continuous" description="exact mode: HeartMotion previewX2, the true position x 2 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="previewX3" valueReference="8" causality="input" variability="continuous" description="exact mode: HeartMotion previewX3, the true position x 3 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="previewX4" valueReference="9" causality="input" variability="continuous" description="exact mode: HeartMotion previewX4, the true position x 4 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="previewX5" valueReference="10" causality="input" variability="continuous" description="exact mode: HeartMotion previewX5, the true position x 5 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="previewX6" valueReference="11" causality="input" variability="continuous" description="exact mode: HeartMotion previewX6, the true position x 6 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="previewX7" valueReference="12" causality="input" variability="continuous" description="exact mode: HeartMotion previewX7, the true position x 7 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="previewX8" valueReference="13" causality="input" variability="continuous" description="exact mode: HeartMotion previewX8, the true position x 8 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="previewX9" valueReference="14" causality="input" variability="continuous" description="exact mode: HeartMotion previewX9, the true position x 9 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="previewX10" valueReference="15" causality="input" variability="continuous" description="exact mode: HeartMotion previewX10, the true position x 10 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="previewX11" valueReference="16" causality="input" variability="continuous" description="exact mode: HeartMotion previewX11, the true position x 11 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="previewX12" valueReference="17" causality="input" variability="continuous" description="exact mode: HeartMotion previewX12, the true position x 12 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="previewX13" valueReference="18" causality="input" variability="continuous" description="exact mode: HeartMotion previewX13, the true position x 13 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="previewX14" valueReference="19" causality="input" variability="continuous" description="exact mode: HeartMotion previewX14, the true position x 14 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="previewX15" valueReference="20" causality="input" variability="continuous" description="exact mode: HeartMotion previewX15, the true position x 15 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="previewX16" valueReference="21" causality="input" variability="continuous" description="exact mode: HeartMotion previewX16, the true position x 16 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="previewX17" valueReference="22" causality="input" variability="continuous" description="exact mode: HeartMotion previewX17, the true position x 17 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="previewX18" valueReference="23" causality="input" variability="continuous" description="exact mode: HeartMotion previewX18, the true position x 18 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="previewX19" valueReference="24" causality="input" variability="continuous" description="exact mode: HeartMotion previewX19, the true position x 19 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="previewX20" valueReference="25" causality="input" variability="continuous" description="exact mode: HeartMotion previewX20, the true position x 20 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="previewX21" valueReference="26" causality="input" variability="continuous" description="exact mode: HeartMotion previewX21, the true position x 21 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="previewX22" valueReference="27" causality="input" variability="continuous" description="exact mode: HeartMotion previewX22, the true position x 22 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="previewX23" valueReference="28" causality="input" variability="continuous" description="exact mode: HeartMotion previewX23, the true position x 23 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="previewX24" valueReference="29" causality="input" variability="continuous" description="exact mode: HeartMotion previewX24, the true position x 24 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="previewX25" valueReference="30" causality="input" variability="continuous" description="exact mode: HeartMotion previewX25, the true position x 25 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="previewX26" valueReference="31" causality="input" variability="continuous" description="exact mode: HeartMotion previewX26, the true position x 26 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="previewX27" valueReference="32" causality="input" variability="continuous" description="exact mode: HeartMotion previewX27, the true position x 27 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="previewX28" valueReference="33" causality="input" variability="continuous" description="exact mode: HeartMotion previewX28, the true position x 28 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="previewX29" valueReference="34" causality="input" variability="continuous" description="exact mode: HeartMotion previewX29, the true position x 29 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="previewX30" valueReference="35" causality="input" variability="continuous" description="exact mode: HeartMotion previewX30, the true position x 30 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="previewX31" valueReference="36" causality="input" variability="continuous" description="exact mode: HeartMotion previewX31, the true position x 31 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="previewX32" valueReference="37" causality="input" variability="continuous" description="exact mode: HeartMotion previewX32, the true position x 32 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="previewX33" valueReference="38" causality="input" variability="continuous" description="exact mode: HeartMotion previewX33, the true position x 33 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="previewX34" valueReference="39" causality="input" variability="continuous" description="exact mode: HeartMotion previewX34, the true position x 34 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="previewX35" valueReference="40" causality="input" variability="continuous" description="exact mode: HeartMotion previewX35, the true position x 35 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="previewX36" valueReference="41" causality="input" variability="continuous" description="exact mode: HeartMotion previewX36, the true position x 36 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="previewX37" valueReference="42" causality="input" variability="continuous" description="exact mode: HeartMotion previewX37, the true position x 37 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="previewX38" valueReference="43" causality="input" variability="continuous" description="exact mode: HeartMotion previewX38, the true position x 38 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="previewX39" valueReference="44" causality="input" variability="continuous" description="exact mode: HeartMotion previewX39, the true position x 39 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="previewX40" valueReference="45" causality="input" variability="continuous" description="exact mode: HeartMotion previewX40, the true position x 40 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="previewX41" valueReference="46" causality="input" variability="continuous" description="exact mode: HeartMotion previewX41, the true position x 41 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="previewX42" valueReference="47" causality="input" variability="continuous" description="exact mode: HeartMotion previewX42, the true position x 42 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="previewX43" valueReference="48" causality="input" variability="continuous" description="exact mode: HeartMotion previewX43, the true position x 43 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="previewX44" valueReference="49" causality="input" variability="continuous" description="exact mode: HeartMotion previewX44, the true position x 44 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="previewX45" valueReference="50" causality="input" variability="continuous" description="exact mode: HeartMotion previewX45, the true position x 45 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="previewX46" valueReference="51" causality="input" variability="continuous" description="exact mode: HeartMotion previewX46, the true position x 46 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="previewX47" valueReference="52" causality="input" variability="continuous" description="exact mode: HeartMotion previewX47, the true position x 47 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="previewX48" valueReference="53" causality="input" variability="continuous" description="exact mode: HeartMotion previewX48, the true position x 48 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="previewX49" valueReference="54" causality="input" variability="continuous" description="exact mode: HeartMotion previewX49, the true position x 49 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="previewX50" valueReference="55" causality="input" variability="continuous" description="exact mode: HeartMotion previewX50, the true position x 50 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="previewX51" valueReference="56" causality="input" variability="continuous" description="exact mode: HeartMotion previewX51, the true position x 51 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="previewX52" valueReference="57" causality="input" variability="continuous" description="exact mode: HeartMotion previewX52, the true position x 52 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="previewX53" valueReference="58" causality="input" variability="continuous" description="exact mode: HeartMotion previewX53, the true position x 53 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="previewX54" valueReference="59" causality="input" variability="continuous" description="exact mode: HeartMotion previewX54, the true position x 54 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="previewX55" valueReference="60" causality="input" variability="continuous" description="exact mode: HeartMotion previewX55, the true position x 55 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="previewX56" valueReference="61" causality="input" variability="continuous" description="exact mode: HeartMotion previewX56, the true position x 56 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="previewX57" valueReference="62" causality="input" variability="continuous" description="exact mode: HeartMotion previewX57, the true position x 57 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="previewX58" valueReference="63" causality="input" variability="continuous" description="exact mode: HeartMotion previewX58, the true position x 58 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="previewX59" valueReference="64" causality="input" variability="continuous" description="exact mode: HeartMotion previewX59, the true position x 59 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="previewX60" valueReference="65" causality="input" variability="continuous" description="exact mode: HeartMotion previewX60, the true position x 60 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="previewX61" valueReference="66" causality="input" variability="continuous" description="exact mode: HeartMotion previewX61, the true position x 61 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="previewX62" valueReference="67" causality="input" variability="continuous" description="exact mode: HeartMotion previewX62, the true position x 62 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="previewX63" valueReference="68" causality="input" variability="continuous" description="exact mode: HeartMotion previewX63, the true position x 63 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="previewX64" valueReference="69" causality="input" variability="continuous" description="exact mode: HeartMotion previewX64, the true position x 64 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="previewX65" valueReference="70" causality="input" variability="continuous" description="exact mode: HeartMotion previewX65, the true position x 65 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="previewX66" valueReference="71" causality="input" variability="continuous" description="exact mode: HeartMotion previewX66, the true position x 66 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="previewX67" valueReference="72" causality="input" variability="continuous" description="exact mode: HeartMotion previewX67, the true position x 67 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="previewX68" valueReference="73" causality="input" variability="continuous" description="exact mode: HeartMotion previewX68, the true position x 68 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="previewX69" valueReference="74" causality="input" variability="continuous" description="exact mode: HeartMotion previewX69, the true position x 69 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="previewX70" valueReference="75" causality="input" variability="continuous" description="exact mode: HeartMotion previewX70, the true position x 70 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="previewX71" valueReference="76" causality="input" variability="continuous" description="exact mode: HeartMotion previewX71, the true position x 71 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="previewX72" valueReference="77" causality="input" variability="continuous" description="exact mode: HeartMotion previewX72, the true position x 72 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="previewX73" valueReference="78" causality="input" variability="continuous" description="exact mode: HeartMotion previewX73, the true position x 73 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="previewX74" valueReference="79" causality="input" variability="continuous" description="exact mode: HeartMotion previewX74, the true position x 74 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="previewX75" valueReference="80" causality="input" variability="continuous" description="exact mode: HeartMotion previewX75, the true position x 75 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="previewX76" valueReference="81" causality="input" variability="continuous" description="exact mode: HeartMotion previewX76, the true position x 76 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="previewX77" valueReference="82" causality="input" variability="continuous" description="exact mode: HeartMotion previewX77, the true position x 77 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="previewX78" valueReference="83" causality="input" variability="continuous" description="exact mode: HeartMotion previewX78, the true position x 78 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="previewX79" valueReference="84" causality="input" variability="continuous" description="exact mode: HeartMotion previewX79, the true position x 79 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="previewX80" valueReference="85" causality="input" variability="continuous" description="exact mode: HeartMotion previewX80, the true position x 80 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="previewX81" valueReference="86" causality="input" variability="continuous" description="exact mode: HeartMotion previewX81, the true position x 81 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="previewX82" valueReference="87" causality="input" variability="continuous" description="exact mode: HeartMotion previewX82, the true position x 82 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="previewX83" valueReference="88" causality="input" variability="continuous" description="exact mode: HeartMotion previewX83, the true position x 83 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="previewX84" valueReference="89" causality="input" variability="continuous" description="exact mode: HeartMotion previewX84, the true position x 84 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="previewX85" valueReference="90" causality="input" variability="continuous" description="exact mode: HeartMotion previewX85, the true position x 85 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="previewX86" valueReference="91" causality="input" variability="continuous" description="exact mode: HeartMotion previewX86, the true position x 86 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="previewX87" valueReference="92" causality="input" variability="continuous" description="exact mode: HeartMotion previewX87, the true position x 87 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="previewX88" valueReference="93" causality="input" variability="continuous" description="exact mode: HeartMotion previewX88, the true position x 88 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="previewX89" valueReference="94" causality="input" variability="continuous" description="exact mode: HeartMotion previewX89, the true position x 89 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="previewX90" valueReference="95" causality="input" variability="continuous" description="exact mode: HeartMotion previewX90, the true position x 90 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="previewX91" valueReference="96" causality="input" variability="continuous" description="exact mode: HeartMotion previewX91, the true position x 91 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="previewX92" valueReference="97" causality="input" variability="continuous" description="exact mode: HeartMotion previewX92, the true position x 92 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="previewX93" valueReference="98" causality="input" variability="continuous" description="exact mode: HeartMotion previewX93, the true position x 93 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="previewX94" valueReference="99" causality="input" variability="continuous" description="exact mode: HeartMotion previewX94, the true position x 94 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="previewX95" valueReference="100" causality="input" variability="continuous" description="exact mode: HeartMotion previewX95, the true position x 95 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="previewX96" valueReference="101" causality="input" variability="continuous" description="exact mode: HeartMotion previewX96, the true position x 96 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="previewX97" valueReference="102" causality="input" variability="continuous" description="exact mode: HeartMotion previewX97, the true position x 97 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="previewX98" valueReference="103" causality="input" variability="continuous" description="exact mode: HeartMotion previewX98, the true position x 98 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="previewX99" valueReference="104" causality="input" variability="continuous" description="exact mode: HeartMotion previewX99, the true position x 99 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="previewX100" valueReference="105" causality="input" variability="continuous" description="exact mode: HeartMotion previewX100, the true position x 100 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="previewX101" valueReference="106" causality="input" variability="continuous" description="exact mode: HeartMotion previewX101, the true position x 101 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="previewX102" valueReference="107" causality="input" variability="continuous" description="exact mode: HeartMotion previewX102, the true position x 102 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="previewX103" valueReference="108" causality="input" variability="continuous" description="exact mode: HeartMotion previewX103, the true position x 103 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="previewX104" valueReference="109" causality="input" variability="continuous" description="exact mode: HeartMotion previewX104, the true position x 104 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="previewX105" valueReference="110" causality="input" variability="continuous" description="exact mode: HeartMotion previewX105, the true position x 105 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="previewX106" valueReference="111" causality="input" variability="continuous" description="exact mode: HeartMotion previewX106, the true position x 106 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="previewX107" valueReference="112" causality="input" variability="continuous" description="exact mode: HeartMotion previewX107, the true position x 107 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="previewX108" valueReference="113" causality="input" variability="continuous" description="exact mode: HeartMotion previewX108, the true position x 108 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="previewX109" valueReference="114" causality="input" variability="continuous" description="exact mode: HeartMotion previewX109, the true position x 109 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="previewX110" valueReference="115" causality="input" variability="continuous" description="exact mode: HeartMotion previewX110, the true position x 110 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="previewX111" valueReference="116" causality="input" variability="continuous" description="exact mode: HeartMotion previewX111, the true position x 111 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="previewX112" valueReference="117" causality="input" variability="continuous" description="exact mode: HeartMotion previewX112, the true position x 112 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="previewX113" valueReference="118" causality="input" variability="continuous" description="exact mode: HeartMotion previewX113, the true position x 113 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="previewX114" valueReference="119" causality="input" variability="continuous" description="exact mode: HeartMotion previewX114, the true position x 114 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="previewX115" valueReference="120" causality="input" variability="continuous" description="exact mode: HeartMotion previewX115, the true position x 115 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="previewX116" valueReference="121" causality="input" variability="continuous" description="exact mode: HeartMotion previewX116, the true position x 116 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="previewX117" valueReference="122" causality="input" variability="continuous" description="exact mode: HeartMotion previewX117, the true position x 117 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="previewX118" valueReference="123" causality="input" variability="continuous" description="exact mode: HeartMotion previewX118, the true position x 118 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="previewX119" valueReference="124" causality="input" variability="continuous" description="exact mode: HeartMotion previewX119, the true position x 119 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="previewX120" valueReference="125" causality="input" variability="continuous" description="exact mode: HeartMotion previewX120, the true position x 120 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="previewX121" valueReference="126" causality="input" variability="continuous" description="exact mode: HeartMotion previewX121, the true position x 121 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="previewX122" valueReference="127" causality="input" variability="continuous" description="exact mode: HeartMotion previewX122, the true position x 122 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="previewX123" valueReference="128" causality="input" variability="continuous" description="exact mode: HeartMotion previewX123, the true position x 123 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="previewX124" valueReference="129" causality="input" variability="continuous" description="exact mode: HeartMotion previewX124, the true position x 124 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="previewX125" valueReference="130" causality="input" variability="continuous" description="exact mode: HeartMotion previewX125, the true position x 125 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="previewX126" valueReference="131" causality="input" variability="continuous" description="exact mode: HeartMotion previewX126, the true position x 126 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="previewX127" valueReference="132" causality="input" variability="continuous" description="exact mode: HeartMotion previewX127, the true position x 127 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="previewX128" valueReference="133" causality="input" variability="continuous" description="exact mode: HeartMotion previewX128, the true position x 128 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="previewX129" valueReference="134" causality="input" variability="continuous" description="exact mode: HeartMotion previewX129, the true position x 129 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="previewX130" valueReference="135" causality="input" variability="continuous" description="exact mode: HeartMotion previewX130, the true position x 130 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="previewX131" valueReference="136" causality="input" variability="continuous" description="exact mode: HeartMotion previewX131, the true position x 131 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="previewX132" valueReference="137" causality="input" variability="continuous" description="exact mode: HeartMotion previewX132, the true position x 132 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="previewX133" valueReference="138" causality="input" variability="continuous" description="exact mode: HeartMotion previewX133, the true position x 133 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="previewX134" valueReference="139" causality="input" variability="continuous" description="exact mode: HeartMotion previewX134, the true position x 134 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="previewX135" valueReference="140" causality="input" variability="continuous" description="exact mode: HeartMotion previewX135, the true position x 135 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="previewX136" valueReference="141" causality="input" variability="continuous" description="exact mode: HeartMotion previewX136, the true position x 136 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="previewX137" valueReference="142" causality="input" variability="continuous" description="exact mode: HeartMotion previewX137, the true position x 137 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="previewX138" valueReference="143" causality="input" variability="continuous" description="exact mode: HeartMotion previewX138, the true position x 138 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="previewX139" valueReference="144" causality="input" variability="continuous" description="exact mode: HeartMotion previewX139, the true position x 139 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="previewX140" valueReference="145" causality="input" variability="continuous" description="exact mode: HeartMotion previewX140, the true position x 140 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="previewX141" valueReference="146" causality="input" variability="continuous" description="exact mode: HeartMotion previewX141, the true position x 141 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="previewX142" valueReference="147" causality="input" variability="continuous" description="exact mode: HeartMotion previewX142, the true position x 142 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="previewX143" valueReference="148" causality="input" variability="continuous" description="exact mode: HeartMotion previewX143, the true position x 143 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="previewX144" valueReference="149" causality="input" variability="continuous" description="exact mode: HeartMotion previewX144, the true position x 144 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="previewX145" valueReference="150" causality="input" variability="continuous" description="exact mode: HeartMotion previewX145, the true position x 145 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="previewX146" valueReference="151" causality="input" variability="continuous" description="exact mode: HeartMotion previewX146, the true position x 146 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="previewX147" valueReference="152" causality="input" variability="continuous" description="exact mode: HeartMotion previewX147, the true position x 147 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="previewX148" valueReference="153" causality="input" variability="continuous" description="exact mode: HeartMotion previewX148, the true position x 148 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="previewX149" valueReference="154" causality="input" variability="continuous" description="exact mode: HeartMotion previewX149, the true position x 149 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="previewX150" valueReference="155" causality="input" variability="continuous" description="exact mode: HeartMotion previewX150, the true position x 150 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="previewX151" valueReference="156" causality="input" variability="continuous" description="exact mode: HeartMotion previewX151, the true position x 151 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="previewX152" valueReference="157" causality="input" variability="continuous" description="exact mode: HeartMotion previewX152, the true position x 152 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="previewX153" valueReference="158" causality="input" variability="continuous" description="exact mode: HeartMotion previewX153, the true position x 153 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="previewX154" valueReference="159" causality="input" variability="continuous" description="exact mode: HeartMotion previewX154, the true position x 154 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="previewX155" valueReference="160" causality="input" variability="continuous" description="exact mode: HeartMotion previewX155, the true position x 155 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="previewX156" valueReference="161" causality="input" variability="continuous" description="exact mode: HeartMotion previewX156, the true position x 156 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="previewX157" valueReference="162" causality="input" variability="continuous" description="exact mode: HeartMotion previewX157, the true position x 157 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="previewX158" valueReference="163" causality="input" variability="continuous" description="exact mode: HeartMotion previewX158, the true position x 158 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="previewX159" valueReference="164" causality="input" variability="continuous" description="exact mode: HeartMotion previewX159, the true position x 159 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="previewX160" valueReference="165" causality="input" variability="continuous" description="exact mode: HeartMotion previewX160, the true position x 160 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="previewX161" valueReference="166" causality="input" variability="continuous" description="exact mode: HeartMotion previewX161, the true position x 161 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="previewX162" valueReference="167" causality="input" variability="continuous" description="exact mode: HeartMotion previewX162, the true position x 162 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="previewX163" valueReference="168" causality="input" variability="continuous" description="exact mode: HeartMotion previewX163, the true position x 163 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="previewX164" valueReference="169" causality="input" variability="continuous" description="exact mode: HeartMotion previewX164, the true position x 164 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="previewX165" valueReference="170" causality="input" variability="continuous" description="exact mode: HeartMotion previewX165, the true position x 165 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="previewX166" valueReference="171" causality="input" variability="continuous" description="exact mode: HeartMotion previewX166, the true position x 166 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="previewX167" valueReference="172" causality="input" variability="continuous" description="exact mode: HeartMotion previewX167, the true position x 167 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="previewX168" valueReference="173" causality="input" variability="continuous" description="exact mode: HeartMotion previewX168, the true position x 168 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="previewX169" valueReference="174" causality="input" variability="continuous" description="exact mode: HeartMotion previewX169, the true position x 169 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="previewX170" valueReference="175" causality="input" variability="continuous" description="exact mode: HeartMotion previewX170, the true position x 170 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="previewX171" valueReference="176" causality="input" variability="continuous" description="exact mode: HeartMotion previewX171, the true position x 171 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="previewX172" valueReference="177" causality="input" variability="continuous" description="exact mode: HeartMotion previewX172, the true position x 172 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="previewX173" valueReference="178" causality="input" variability="continuous" description="exact mode: HeartMotion previewX173, the true position x 173 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="previewX174" valueReference="179" causality="input" variability="continuous" description="exact mode: HeartMotion previewX174, the true position x 174 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="previewX175" valueReference="180" causality="input" variability="continuous" description="exact mode: HeartMotion previewX175, the true position x 175 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="previewX176" valueReference="181" causality="input" variability="continuous" description="exact mode: HeartMotion previewX176, the true position x 176 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="previewX177" valueReference="182" causality="input" variability="continuous" description="exact mode: HeartMotion previewX177, the true position x 177 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="previewX178" valueReference="183" causality="input" variability="continuous" description="exact mode: HeartMotion previewX178, the true position x 178 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="previewX179" valueReference="184" causality="input" variability="continuous" description="exact mode: HeartMotion previewX179, the true position x 179 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="previewX180" valueReference="185" causality="input" variability="continuous" description="exact mode: HeartMotion previewX180, the true position x 180 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="previewX181" valueReference="186" causality="input" variability="continuous" description="exact mode: HeartMotion previewX181, the true position x 181 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="previewX182" valueReference="187" causality="input" variability="continuous" description="exact mode: HeartMotion previewX182, the true position x 182 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="previewX183" valueReference="188" causality="input" variability="continuous" description="exact mode: HeartMotion previewX183, the true position x 183 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="previewX184" valueReference="189" causality="input" variability="continuous" description="exact mode: HeartMotion previewX184, the true position x 184 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="previewX185" valueReference="190" causality="input" variability="continuous" description="exact mode: HeartMotion previewX185, the true position x 185 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="previewX186" valueReference="191" causality="input" variability="continuous" description="exact mode: HeartMotion previewX186, the true position x 186 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="previewX187" valueReference="192" causality="input" variability="continuous" description="exact mode: HeartMotion previewX187, the true position x 187 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="previewX188" valueReference="193" causality="input" variability="continuous" description="exact mode: HeartMotion previewX188, the true position x 188 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="previewX189" valueReference="194" causality="input" variability="continuous" description="exact mode: HeartMotion previewX189, the true position x 189 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="previewX190" valueReference="195" causality="input" variability="continuous" description="exact mode: HeartMotion previewX190, the true position x 190 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="previewX191" valueReference="196" causality="input" variability="continuous" description="exact mode: HeartMotion previewX191, the true position x 191 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="previewX192" valueReference="197" causality="input" variability="continuous" description="exact mode: HeartMotion previewX192, the true position x 192 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="previewX193" valueReference="198" causality="input" variability="continuous" description="exact mode: HeartMotion previewX193, the true position x 193 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="previewX194" valueReference="199" causality="input" variability="continuous" description="exact mode: HeartMotion previewX194, the true position x 194 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="previewX195" valueReference="200" causality="input" variability="continuous" description="exact mode: HeartMotion previewX195, the true position x 195 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="previewX196" valueReference="201" causality="input" variability="continuous" description="exact mode: HeartMotion previewX196, the true position x 196 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="previewX197" valueReference="202" causality="input" variability="continuous" description="exact mode: HeartMotion previewX197, the true position x 197 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="previewX198" valueReference="203" causality="input" variability="continuous" description="exact mode: HeartMotion previewX198, the true position x 198 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="previewX199" valueReference="204" causality="input" variability="continuous" description="exact mode: HeartMotion previewX199, the true position x 199 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="previewX200" valueReference="205" causality="input" variability="continuous" description="exact mode: HeartMotion previewX200, the true position x 200 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="previewY1" valueReference="206" causality="input" variability="continuous" description="exact mode: HeartMotion previewY1, the true position y 1 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="previewY2" valueReference="207" causality="input" variability="continuous" description="exact mode: HeartMotion previewY2, the true position y 2 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="previewY3" valueReference="208" causality="input" variability="continuous" description="exact mode: HeartMotion previewY3, the true position y 3 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="previewY4" valueReference="209" causality="input" variability="continuous" description="exact mode: HeartMotion previewY4, the true position y 4 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="previewY5" valueReference="210" causality="input" variability="continuous" description="exact mode: HeartMotion previewY5, the true position y 5 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="previewY6" valueReference="211" causality="input" variability="continuous" description="exact mode: HeartMotion previewY6, the true position y 6 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="previewY7" valueReference="212" causality="input" variability="continuous" description="exact mode: HeartMotion previewY7, the true position y 7 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="previewY8" valueReference="213" causality="input" variability="continuous" description="exact mode: HeartMotion previewY8, the true position y 8 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="previewY9" valueReference="214" causality="input" variability="continuous" description="exact mode: HeartMotion previewY9, the true position y 9 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="previewY10" valueReference="215" causality="input" variability="continuous" description="exact mode: HeartMotion previewY10, the true position y 10 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="previewY11" valueReference="216" causality="input" variability="continuous" description="exact mode: HeartMotion previewY11, the true position y 11 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="previewY12" valueReference="217" causality="input" variability="continuous" description="exact mode: HeartMotion previewY12, the true position y 12 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="previewY13" valueReference="218" causality="input" variability="continuous" description="exact mode: HeartMotion previewY13, the true position y 13 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="previewY14" valueReference="219" causality="input" variability="continuous" description="exact mode: HeartMotion previewY14, the true position y 14 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="previewY15" valueReference="220" causality="input" variability="continuous" description="exact mode: HeartMotion previewY15, the true position y 15 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="previewY16" valueReference="221" causality="input" variability="continuous" description="exact mode: HeartMotion previewY16, the true position y 16 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="previewY17" valueReference="222" causality="input" variability="continuous" description="exact mode: HeartMotion previewY17, the true position y 17 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="previewY18" valueReference="223" causality="input" variability="continuous" description="exact mode: HeartMotion previewY18, the true position y 18 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="previewY19" valueReference="224" causality="input" variability="continuous" description="exact mode: HeartMotion previewY19, the true position y 19 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="previewY20" valueReference="225" causality="input" variability="continuous" description="exact mode: HeartMotion previewY20, the true position y 20 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="previewY21" valueReference="226" causality="input" variability="continuous" description="exact mode: HeartMotion previewY21, the true position y 21 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="previewY22" valueReference="227" causality="input" variability="continuous" description="exact mode: HeartMotion previewY22, the true position y 22 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="previewY23" valueReference="228" causality="input" variability="continuous" description="exact mode: HeartMotion previewY23, the true position y 23 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="previewY24" valueReference="229" causality="input" variability="continuous" description="exact mode: HeartMotion previewY24, the true position y 24 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="previewY25" valueReference="230" causality="input" variability="continuous" description="exact mode: HeartMotion previewY25, the true position y 25 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="previewY26" valueReference="231" causality="input" variability="continuous" description="exact mode: HeartMotion previewY26, the true position y 26 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="previewY27" valueReference="232" causality="input" variability="continuous" description="exact mode: HeartMotion previewY27, the true position y 27 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="previewY28" valueReference="233" causality="input" variability="continuous" description="exact mode: HeartMotion previewY28, the true position y 28 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="previewY29" valueReference="234" causality="input" variability="continuous" description="exact mode: HeartMotion previewY29, the true position y 29 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="previewY30" valueReference="235" causality="input" variability="continuous" description="exact mode: HeartMotion previewY30, the true position y 30 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="previewY31" valueReference="236" causality="input" variability="continuous" description="exact mode: HeartMotion previewY31, the true position y 31 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="previewY32" valueReference="237" causality="input" variability="continuous" description="exact mode: HeartMotion previewY32, the true position y 32 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="previewY33" valueReference="238" causality="input" variability="continuous" description="exact mode: HeartMotion previewY33, the true position y 33 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="previewY34" valueReference="239" causality="input" variability="continuous" description="exact mode: HeartMotion previewY34, the true position y 34 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="previewY35" valueReference="240" causality="input" variability="continuous" description="exact mode: HeartMotion previewY35, the true position y 35 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="previewY36" valueReference="241" causality="input" variability="continuous" description="exact mode: HeartMotion previewY36, the true position y 36 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="previewY37" valueReference="242" causality="input" variability="continuous" description="exact mode: HeartMotion previewY37, the true position y 37 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="previewY38" valueReference="243" causality="input" variability="continuous" description="exact mode: HeartMotion previewY38, the true position y 38 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="previewY39" valueReference="244" causality="input" variability="continuous" description="exact mode: HeartMotion previewY39, the true position y 39 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="previewY40" valueReference="245" causality="input" variability="continuous" description="exact mode: HeartMotion previewY40, the true position y 40 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="previewY41" valueReference="246" causality="input" variability="continuous" description="exact mode: HeartMotion previewY41, the true position y 41 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="previewY42" valueReference="247" causality="input" variability="continuous" description="exact mode: HeartMotion previewY42, the true position y 42 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="previewY43" valueReference="248" causality="input" variability="continuous" description="exact mode: HeartMotion previewY43, the true position y 43 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="previewY44" valueReference="249" causality="input" variability="continuous" description="exact mode: HeartMotion previewY44, the true position y 44 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="previewY45" valueReference="250" causality="input" variability="continuous" description="exact mode: HeartMotion previewY45, the true position y 45 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="previewY46" valueReference="251" causality="input" variability="continuous" description="exact mode: HeartMotion previewY46, the true position y 46 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="previewY47" valueReference="252" causality="input" variability="continuous" description="exact mode: HeartMotion previewY47, the true position y 47 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="previewY48" valueReference="253" causality="input" variability="continuous" description="exact mode: HeartMotion previewY48, the true position y 48 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="previewY49" valueReference="254" causality="input" variability="continuous" description="exact mode: HeartMotion previewY49, the true position y 49 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="previewY50" valueReference="255" causality="input" variability="continuous" description="exact mode: HeartMotion previewY50, the true position y 50 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="previewY51" valueReference="256" causality="input" variability="continuous" description="exact mode: HeartMotion previewY51, the true position y 51 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="previewY52" valueReference="257" causality="input" variability="continuous" description="exact mode: HeartMotion previewY52, the true position y 52 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="previewY53" valueReference="258" causality="input" variability="continuous" description="exact mode: HeartMotion previewY53, the true position y 53 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="previewY54" valueReference="259" causality="input" variability="continuous" description="exact mode: HeartMotion previewY54, the true position y 54 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="previewY55" valueReference="260" causality="input" variability="continuous" description="exact mode: HeartMotion previewY55, the true position y 55 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="previewY56" valueReference="261" causality="input" variability="continuous" description="exact mode: HeartMotion previewY56, the true position y 56 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="previewY57" valueReference="262" causality="input" variability="continuous" description="exact mode: HeartMotion previewY57, the true position y 57 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="previewY58" valueReference="263" causality="input" variability="continuous" description="exact mode: HeartMotion previewY58, the true position y 58 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="previewY59" valueReference="264" causality="input" variability="continuous" description="exact mode: HeartMotion previewY59, the true position y 59 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="previewY60" valueReference="265" causality="input" variability="continuous" description="exact mode: HeartMotion previewY60, the true position y 60 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="previewY61" valueReference="266" causality="input" variability="continuous" description="exact mode: HeartMotion previewY61, the true position y 61 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="previewY62" valueReference="267" causality="input" variability="continuous" description="exact mode: HeartMotion previewY62, the true position y 62 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="previewY63" valueReference="268" causality="input" variability="continuous" description="exact mode: HeartMotion previewY63, the true position y 63 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="previewY64" valueReference="269" causality="input" variability="continuous" description="exact mode: HeartMotion previewY64, the true position y 64 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="previewY65" valueReference="270" causality="input" variability="continuous" description="exact mode: HeartMotion previewY65, the true position y 65 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="previewY66" valueReference="271" causality="input" variability="continuous" description="exact mode: HeartMotion previewY66, the true position y 66 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="previewY67" valueReference="272" causality="input" variability="continuous" description="exact mode: HeartMotion previewY67, the true position y 67 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="previewY68" valueReference="273" causality="input" variability="continuous" description="exact mode: HeartMotion previewY68, the true position y 68 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="previewY69" valueReference="274" causality="input" variability="continuous" description="exact mode: HeartMotion previewY69, the true position y 69 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="previewY70" valueReference="275" causality="input" variability="continuous" description="exact mode: HeartMotion previewY70, the true position y 70 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="previewY71" valueReference="276" causality="input" variability="continuous" description="exact mode: HeartMotion previewY71, the true position y 71 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="previewY72" valueReference="277" causality="input" variability="continuous" description="exact mode: HeartMotion previewY72, the true position y 72 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="previewY73" valueReference="278" causality="input" variability="continuous" description="exact mode: HeartMotion previewY73, the true position y 73 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="previewY74" valueReference="279" causality="input" variability="continuous" description="exact mode: HeartMotion previewY74, the true position y 74 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="previewY75" valueReference="280" causality="input" variability="continuous" description="exact mode: HeartMotion previewY75, the true position y 75 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="previewY76" valueReference="281" causality="input" variability="continuous" description="exact mode: HeartMotion previewY76, the true position y 76 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="previewY77" valueReference="282" causality="input" variability="continuous" description="exact mode: HeartMotion previewY77, the true position y 77 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="previewY78" valueReference="283" causality="input" variability="continuous" description="exact mode: HeartMotion previewY78, the true position y 78 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="previewY79" valueReference="284" causality="input" variability="continuous" description="exact mode: HeartMotion previewY79, the true position y 79 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="previewY80" valueReference="285" causality="input" variability="continuous" description="exact mode: HeartMotion previewY80, the true position y 80 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="previewY81" valueReference="286" causality="input" variability="continuous" description="exact mode: HeartMotion previewY81, the true position y 81 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="previewY82" valueReference="287" causality="input" variability="continuous" description="exact mode: HeartMotion previewY82, the true position y 82 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="previewY83" valueReference="288" causality="input" variability="continuous" description="exact mode: HeartMotion previewY83, the true position y 83 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="previewY84" valueReference="289" causality="input" variability="continuous" description="exact mode: HeartMotion previewY84, the true position y 84 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="previewY85" valueReference="290" causality="input" variability="continuous" description="exact mode: HeartMotion previewY85, the true position y 85 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="previewY86" valueReference="291" causality="input" variability="continuous" description="exact mode: HeartMotion previewY86, the true position y 86 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="previewY87" valueReference="292" causality="input" variability="continuous" description="exact mode: HeartMotion previewY87, the true position y 87 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="previewY88" valueReference="293" causality="input" variability="continuous" description="exact mode: HeartMotion previewY88, the true position y 88 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="previewY89" valueReference="294" causality="input" variability="continuous" description="exact mode: HeartMotion previewY89, the true position y 89 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="previewY90" valueReference="295" causality="input" variability="continuous" description="exact mode: HeartMotion previewY90, the true position y 90 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="previewY91" valueReference="296" causality="input" variability="continuous" description="exact mode: HeartMotion previewY91, the true position y 91 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="previewY92" valueReference="297" causality="input" variability="continuous" description="exact mode: HeartMotion previewY92, the true position y 92 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="previewY93" valueReference="298" causality="input" variability="continuous" description="exact mode: HeartMotion previewY93, the true position y 93 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="previewY94" valueReference="299" causality="input" variability="continuous" description="exact mode: HeartMotion previewY94, the true position y 94 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="previewY95" valueReference="300" causality="input" variability="continuous" description="exact mode: HeartMotion previewY95, the true position y 95 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="previewY96" valueReference="301" causality="input" variability="continuous" description="exact mode: HeartMotion previewY96, the true position y 96 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="previewY97" valueReference="302" causality="input" variability="continuous" description="exact mode: HeartMotion previewY97, the true position y 97 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="previewY98" valueReference="303" causality="input" variability="continuous" description="exact mode: HeartMotion previewY98, the true position y 98 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="previewY99" valueReference="304" causality="input" variability="continuous" description="exact mode: HeartMotion previewY99, the true position y 99 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="previewY100" valueReference="305" causality="input" variability="continuous" description="exact mode: HeartMotion previewY100, the true position y 100 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="previewY101" valueReference="306" causality="input" variability="continuous" description="exact mode: HeartMotion previewY101, the true position y 101 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="previewY102" valueReference="307" causality="input" variability="continuous" description="exact mode: HeartMotion previewY102, the true position y 102 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="previewY103" valueReference="308" causality="input" variability="continuous" description="exact mode: HeartMotion previewY103, the true position y 103 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="previewY104" valueReference="309" causality="input" variability="continuous" description="exact mode: HeartMotion previewY104, the true position y 104 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="previewY105" valueReference="310" causality="input" variability="continuous" description="exact mode: HeartMotion previewY105, the true position y 105 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="previewY106" valueReference="311" causality="input" variability="continuous" description="exact mode: HeartMotion previewY106, the true position y 106 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="previewY107" valueReference="312" causality="input" variability="continuous" description="exact mode: HeartMotion previewY107, the true position y 107 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="previewY108" valueReference="313" causality="input" variability="continuous" description="exact mode: HeartMotion previewY108, the true position y 108 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="previewY109" valueReference="314" causality="input" variability="continuous" description="exact mode: HeartMotion previewY109, the true position y 109 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="previewY110" valueReference="315" causality="input" variability="continuous" description="exact mode: HeartMotion previewY110, the true position y 110 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="previewY111" valueReference="316" causality="input" variability="continuous" description="exact mode: HeartMotion previewY111, the true position y 111 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="previewY112" valueReference="317" causality="input" variability="continuous" description="exact mode: HeartMotion previewY112, the true position y 112 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="previewY113" valueReference="318" causality="input" variability="continuous" description="exact mode: HeartMotion previewY113, the true position y 113 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="previewY114" valueReference="319" causality="input" variability="continuous" description="exact mode: HeartMotion previewY114, the true position y 114 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="previewY115" valueReference="320" causality="input" variability="continuous" description="exact mode: HeartMotion previewY115, the true position y 115 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="previewY116" valueReference="321" causality="input" variability="continuous" description="exact mode: HeartMotion previewY116, the true position y 116 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="previewY117" valueReference="322" causality="input" variability="continuous" description="exact mode: HeartMotion previewY117, the true position y 117 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="previewY118" valueReference="323" causality="input" variability="continuous" description="exact mode: HeartMotion previewY118, the true position y 118 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="previewY119" valueReference="324" causality="input" variability="continuous" description="exact mode: HeartMotion previewY119, the true position y 119 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="previewY120" valueReference="325" causality="input" variability="continuous" description="exact mode: HeartMotion previewY120, the true position y 120 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="previewY121" valueReference="326" causality="input" variability="continuous" description="exact mode: HeartMotion previewY121, the true position y 121 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="previewY122" valueReference="327" causality="input" variability="continuous" description="exact mode: HeartMotion previewY122, the true position y 122 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="previewY123" valueReference="328" causality="input" variability="continuous" description="exact mode: HeartMotion previewY123, the true position y 123 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="previewY124" valueReference="329" causality="input" variability="continuous" description="exact mode: HeartMotion previewY124, the true position y 124 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="previewY125" valueReference="330" causality="input" variability="continuous" description="exact mode: HeartMotion previewY125, the true position y 125 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="previewY126" valueReference="331" causality="input" variability="continuous" description="exact mode: HeartMotion previewY126, the true position y 126 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="previewY127" valueReference="332" causality="input" variability="continuous" description="exact mode: HeartMotion previewY127, the true position y 127 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="previewY128" valueReference="333" causality="input" variability="continuous" description="exact mode: HeartMotion previewY128, the true position y 128 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="previewY129" valueReference="334" causality="input" variability="continuous" description="exact mode: HeartMotion previewY129, the true position y 129 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="previewY130" valueReference="335" causality="input" variability="continuous" description="exact mode: HeartMotion previewY130, the true position y 130 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="previewY131" valueReference="336" causality="input" variability="continuous" description="exact mode: HeartMotion previewY131, the true position y 131 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="previewY132" valueReference="337" causality="input" variability="continuous" description="exact mode: HeartMotion previewY132, the true position y 132 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="previewY133" valueReference="338" causality="input" variability="continuous" description="exact mode: HeartMotion previewY133, the true position y 133 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="previewY134" valueReference="339" causality="input" variability="continuous" description="exact mode: HeartMotion previewY134, the true position y 134 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="previewY135" valueReference="340" causality="input" variability="continuous" description="exact mode: HeartMotion previewY135, the true position y 135 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="previewY136" valueReference="341" causality="input" variability="continuous" description="exact mode: HeartMotion previewY136, the true position y 136 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="previewY137" valueReference="342" causality="input" variability="continuous" description="exact mode: HeartMotion previewY137, the true position y 137 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="previewY138" valueReference="343" causality="input" variability="continuous" description="exact mode: HeartMotion previewY138, the true position y 138 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="previewY139" valueReference="344" causality="input" variability="continuous" description="exact mode: HeartMotion previewY139, the true position y 139 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="previewY140" valueReference="345" causality="input" variability="continuous" description="exact mode: HeartMotion previewY140, the true position y 140 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="previewY141" valueReference="346" causality="input" variability="continuous" description="exact mode: HeartMotion previewY141, the true position y 141 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="previewY142" valueReference="347" causality="input" variability="continuous" description="exact mode: HeartMotion previewY142, the true position y 142 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="previewY143" valueReference="348" causality="input" variability="continuous" description="exact mode: HeartMotion previewY143, the true position y 143 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="previewY144" valueReference="349" causality="input" variability="continuous" description="exact mode: HeartMotion previewY144, the true position y 144 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="previewY145" valueReference="350" causality="input" variability="continuous" description="exact mode: HeartMotion previewY145, the true position y 145 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="previewY146" valueReference="351" causality="input" variability="continuous" description="exact mode: HeartMotion previewY146, the true position y 146 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="previewY147" valueReference="352" causality="input" variability="continuous" description="exact mode: HeartMotion previewY147, the true position y 147 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="previewY148" valueReference="353" causality="input" variability="continuous" description="exact mode: HeartMotion previewY148, the true position y 148 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="previewY149" valueReference="354" causality="input" variability="continuous" description="exact mode: HeartMotion previewY149, the true position y 149 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="previewY150" valueReference="355" causality="input" variability="continuous" description="exact mode: HeartMotion previewY150, the true position y 150 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="previewY151" valueReference="356" causality="input" variability="continuous" description="exact mode: HeartMotion previewY151, the true position y 151 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="previewY152" valueReference="357" causality="input" variability="continuous" description="exact mode: HeartMotion previewY152, the true position y 152 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="previewY153" valueReference="358" causality="input" variability="continuous" description="exact mode: HeartMotion previewY153, the true position y 153 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="previewY154" valueReference="359" causality="input" variability="continuous" description="exact mode: HeartMotion previewY154, the true position y 154 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="previewY155" valueReference="360" causality="input" variability="continuous" description="exact mode: HeartMotion previewY155, the true position y 155 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="previewY156" valueReference="361" causality="input" variability="continuous" description="exact mode: HeartMotion previewY156, the true position y 156 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="previewY157" valueReference="362" causality="input" variability="continuous" description="exact mode: HeartMotion previewY157, the true position y 157 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="previewY158" valueReference="363" causality="input" variability="continuous" description="exact mode: HeartMotion previewY158, the true position y 158 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="previewY159" valueReference="364" causality="input" variability="continuous" description="exact mode: HeartMotion previewY159, the true position y 159 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="previewY160" valueReference="365" causality="input" variability="continuous" description="exact mode: HeartMotion previewY160, the true position y 160 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="previewY161" valueReference="366" causality="input" variability="continuous" description="exact mode: HeartMotion previewY161, the true position y 161 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="previewY162" valueReference="367" causality="input" variability="continuous" description="exact mode: HeartMotion previewY162, the true position y 162 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="previewY163" valueReference="368" causality="input" variability="continuous" description="exact mode: HeartMotion previewY163, the true position y 163 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="previewY164" valueReference="369" causality="input" variability="continuous" description="exact mode: HeartMotion previewY164, the true position y 164 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="previewY165" valueReference="370" causality="input" variability="continuous" description="exact mode: HeartMotion previewY165, the true position y 165 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="previewY166" valueReference="371" causality="input" variability="continuous" description="exact mode: HeartMotion previewY166, the true position y 166 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="previewY167" valueReference="372" causality="input" variability="continuous" description="exact mode: HeartMotion previewY167, the true position y 167 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="previewY168" valueReference="373" causality="input" variability="continuous" description="exact mode: HeartMotion previewY168, the true position y 168 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="previewY169" valueReference="374" causality="input" variability="continuous" description="exact mode: HeartMotion previewY169, the true position y 169 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="previewY170" valueReference="375" causality="input" variability="continuous" description="exact mode: HeartMotion previewY170, the true position y 170 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="previewY171" valueReference="376" causality="input" variability="continuous" description="exact mode: HeartMotion previewY171, the true position y 171 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="previewY172" valueReference="377" causality="input" variability="continuous" description="exact mode: HeartMotion previewY172, the true position y 172 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="previewY173" valueReference="378" causality="input" variability="continuous" description="exact mode: HeartMotion previewY173, the true position y 173 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="previewY174" valueReference="379" causality="input" variability="continuous" description="exact mode: HeartMotion previewY174, the true position y 174 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="previewY175" valueReference="380" causality="input" variability="continuous" description="exact mode: HeartMotion previewY175, the true position y 175 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="previewY176" valueReference="381" causality="input" variability="continuous" description="exact mode: HeartMotion previewY176, the true position y 176 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="previewY177" valueReference="382" causality="input" variability="continuous" description="exact mode: HeartMotion previewY177, the true position y 177 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="previewY178" valueReference="383" causality="input" variability="continuous" description="exact mode: HeartMotion previewY178, the true position y 178 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="previewY179" valueReference="384" causality="input" variability="continuous" description="exact mode: HeartMotion previewY179, the true position y 179 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="previewY180" valueReference="385" causality="input" variability="continuous" description="exact mode: HeartMotion previewY180, the true position y 180 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="previewY181" valueReference="386" causality="input" variability="continuous" description="exact mode: HeartMotion previewY181, the true position y 181 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="previewY182" valueReference="387" causality="input" variability="continuous" description="exact mode: HeartMotion previewY182, the true position y 182 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="previewY183" valueReference="388" causality="input" variability="continuous" description="exact mode: HeartMotion previewY183, the true position y 183 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="previewY184" valueReference="389" causality="input" variability="continuous" description="exact mode: HeartMotion previewY184, the true position y 184 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="previewY185" valueReference="390" causality="input" variability="continuous" description="exact mode: HeartMotion previewY185, the true position y 185 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="previewY186" valueReference="391" causality="input" variability="continuous" description="exact mode: HeartMotion previewY186, the true position y 186 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="previewY187" valueReference="392" causality="input" variability="continuous" description="exact mode: HeartMotion previewY187, the true position y 187 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="previewY188" valueReference="393" causality="input" variability="continuous" description="exact mode: HeartMotion previewY188, the true position y 188 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="previewY189" valueReference="394" causality="input" variability="continuous" description="exact mode: HeartMotion previewY189, the true position y 189 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="previewY190" valueReference="395" causality="input" variability="continuous" description="exact mode: HeartMotion previewY190, the true position y 190 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="previewY191" valueReference="396" causality="input" variability="continuous" description="exact mode: HeartMotion previewY191, the true position y 191 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="previewY192" valueReference="397" causality="input" variability="continuous" description="exact mode: HeartMotion previewY192, the true position y 192 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="previewY193" valueReference="398" causality="input" variability="continuous" description="exact mode: HeartMotion previewY193, the true position y 193 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="previewY194" valueReference="399" causality="input" variability="continuous" description="exact mode: HeartMotion previewY194, the true position y 194 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="previewY195" valueReference="400" causality="input" variability="continuous" description="exact mode: HeartMotion previewY195, the true position y 195 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="previewY196" valueReference="401" causality="input" variability="continuous" description="exact mode: HeartMotion previewY196, the true position y 196 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="previewY197" valueReference="402" causality="input" variability="continuous" description="exact mode: HeartMotion previewY197, the true position y 197 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="previewY198" valueReference="403" causality="input" variability="continuous" description="exact mode: HeartMotion previewY198, the true position y 198 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="previewY199" valueReference="404" causality="input" variability="continuous" description="exact mode: HeartMotion previewY199, the true position y 199 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="previewY200" valueReference="405" causality="input" variability="continuous" description="exact mode: HeartMotion previewY200, the true position y 200 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="previewZ1" valueReference="406" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ1, the true position z 1 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="previewZ2" valueReference="407" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ2, the true position z 2 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="previewZ3" valueReference="408" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ3, the true position z 3 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="previewZ4" valueReference="409" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ4, the true position z 4 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="previewZ5" valueReference="410" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ5, the true position z 5 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="previewZ6" valueReference="411" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ6, the true position z 6 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="previewZ7" valueReference="412" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ7, the true position z 7 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="previewZ8" valueReference="413" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ8, the true position z 8 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="previewZ9" valueReference="414" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ9, the true position z 9 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="previewZ10" valueReference="415" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ10, the true position z 10 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="previewZ11" valueReference="416" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ11, the true position z 11 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="previewZ12" valueReference="417" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ12, the true position z 12 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="previewZ13" valueReference="418" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ13, the true position z 13 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="previewZ14" valueReference="419" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ14, the true position z 14 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="previewZ15" valueReference="420" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ15, the true position z 15 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="previewZ16" valueReference="421" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ16, the true position z 16 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="previewZ17" valueReference="422" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ17, the true position z 17 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="previewZ18" valueReference="423" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ18, the true position z 18 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="previewZ19" valueReference="424" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ19, the true position z 19 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="previewZ20" valueReference="425" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ20, the true position z 20 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="previewZ21" valueReference="426" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ21, the true position z 21 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="previewZ22" valueReference="427" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ22, the true position z 22 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="previewZ23" valueReference="428" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ23, the true position z 23 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="previewZ24" valueReference="429" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ24, the true position z 24 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="previewZ25" valueReference="430" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ25, the true position z 25 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="previewZ26" valueReference="431" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ26, the true position z 26 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="previewZ27" valueReference="432" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ27, the true position z 27 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="previewZ28" valueReference="433" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ28, the true position z 28 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="previewZ29" valueReference="434" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ29, the true position z 29 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="previewZ30" valueReference="435" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ30, the true position z 30 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="previewZ31" valueReference="436" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ31, the true position z 31 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="previewZ32" valueReference="437" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ32, the true position z 32 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="previewZ33" valueReference="438" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ33, the true position z 33 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="previewZ34" valueReference="439" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ34, the true position z 34 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="previewZ35" valueReference="440" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ35, the true position z 35 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="previewZ36" valueReference="441" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ36, the true position z 36 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="previewZ37" valueReference="442" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ37, the true position z 37 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="previewZ38" valueReference="443" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ38, the true position z 38 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="previewZ39" valueReference="444" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ39, the true position z 39 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="previewZ40" valueReference="445" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ40, the true position z 40 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="previewZ41" valueReference="446" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ41, the true position z 41 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="previewZ42" valueReference="447" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ42, the true position z 42 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="previewZ43" valueReference="448" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ43, the true position z 43 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="previewZ44" valueReference="449" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ44, the true position z 44 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="previewZ45" valueReference="450" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ45, the true position z 45 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="previewZ46" valueReference="451" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ46, the true position z 46 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="previewZ47" valueReference="452" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ47, the true position z 47 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="previewZ48" valueReference="453" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ48, the true position z 48 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="previewZ49" valueReference="454" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ49, the true position z 49 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="previewZ50" valueReference="455" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ50, the true position z 50 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="previewZ51" valueReference="456" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ51, the true position z 51 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="previewZ52" valueReference="457" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ52, the true position z 52 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="previewZ53" valueReference="458" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ53, the true position z 53 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="previewZ54" valueReference="459" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ54, the true position z 54 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="previewZ55" valueReference="460" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ55, the true position z 55 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="previewZ56" valueReference="461" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ56, the true position z 56 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="previewZ57" valueReference="462" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ57, the true position z 57 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="previewZ58" valueReference="463" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ58, the true position z 58 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="previewZ59" valueReference="464" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ59, the true position z 59 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="previewZ60" valueReference="465" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ60, the true position z 60 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="previewZ61" valueReference="466" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ61, the true position z 61 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="previewZ62" valueReference="467" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ62, the true position z 62 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="previewZ63" valueReference="468" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ63, the true position z 63 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="previewZ64" valueReference="469" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ64, the true position z 64 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="previewZ65" valueReference="470" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ65, the true position z 65 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="previewZ66" valueReference="471" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ66, the true position z 66 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="previewZ67" valueReference="472" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ67, the true position z 67 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="previewZ68" valueReference="473" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ68, the true position z 68 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="previewZ69" valueReference="474" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ69, the true position z 69 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="previewZ70" valueReference="475" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ70, the true position z 70 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="previewZ71" valueReference="476" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ71, the true position z 71 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="previewZ72" valueReference="477" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ72, the true position z 72 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="previewZ73" valueReference="478" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ73, the true position z 73 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="previewZ74" valueReference="479" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ74, the true position z 74 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="previewZ75" valueReference="480" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ75, the true position z 75 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="previewZ76" valueReference="481" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ76, the true position z 76 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="previewZ77" valueReference="482" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ77, the true position z 77 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="previewZ78" valueReference="483" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ78, the true position z 78 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="previewZ79" valueReference="484" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ79, the true position z 79 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="previewZ80" valueReference="485" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ80, the true position z 80 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="previewZ81" valueReference="486" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ81, the true position z 81 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="previewZ82" valueReference="487" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ82, the true position z 82 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="previewZ83" valueReference="488" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ83, the true position z 83 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="previewZ84" valueReference="489" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ84, the true position z 84 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="previewZ85" valueReference="490" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ85, the true position z 85 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="previewZ86" valueReference="491" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ86, the true position z 86 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="previewZ87" valueReference="492" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ87, the true position z 87 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="previewZ88" valueReference="493" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ88, the true position z 88 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="previewZ89" valueReference="494" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ89, the true position z 89 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="previewZ90" valueReference="495" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ90, the true position z 90 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="previewZ91" valueReference="496" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ91, the true position z 91 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="previewZ92" valueReference="497" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ92, the true position z 92 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="previewZ93" valueReference="498" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ93, the true position z 93 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="previewZ94" valueReference="499" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ94, the true position z 94 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="previewZ95" valueReference="500" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ95, the true position z 95 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="previewZ96" valueReference="501" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ96, the true position z 96 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="previewZ97" valueReference="502" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ97, the true position z 97 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="previewZ98" valueReference="503" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ98, the true position z 98 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="previewZ99" valueReference="504" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ99, the true position z 99 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="previewZ100" valueReference="505" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ100, the true position z 100 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="previewZ101" valueReference="506" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ101, the true position z 101 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="previewZ102" valueReference="507" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ102, the true position z 102 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="previewZ103" valueReference="508" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ103, the true position z 103 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="previewZ104" valueReference="509" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ104, the true position z 104 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="previewZ105" valueReference="510" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ105, the true position z 105 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="previewZ106" valueReference="511" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ106, the true position z 106 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="previewZ107" valueReference="512" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ107, the true position z 107 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="previewZ108" valueReference="513" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ108, the true position z 108 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="previewZ109" valueReference="514" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ109, the true position z 109 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="previewZ110" valueReference="515" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ110, the true position z 110 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="previewZ111" valueReference="516" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ111, the true position z 111 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="previewZ112" valueReference="517" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ112, the true position z 112 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="previewZ113" valueReference="518" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ113, the true position z 113 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="previewZ114" valueReference="519" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ114, the true position z 114 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="previewZ115" valueReference="520" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ115, the true position z 115 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="previewZ116" valueReference="521" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ116, the true position z 116 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="previewZ117" valueReference="522" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ117, the true position z 117 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="previewZ118" valueReference="523" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ118, the true position z 118 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="previewZ119" valueReference="524" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ119, the true position z 119 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="previewZ120" valueReference="525" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ120, the true position z 120 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="previewZ121" valueReference="526" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ121, the true position z 121 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="previewZ122" valueReference="527" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ122, the true position z 122 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="previewZ123" valueReference="528" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ123, the true position z 123 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="previewZ124" valueReference="529" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ124, the true position z 124 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="previewZ125" valueReference="530" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ125, the true position z 125 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="previewZ126" valueReference="531" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ126, the true position z 126 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="previewZ127" valueReference="532" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ127, the true position z 127 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="previewZ128" valueReference="533" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ128, the true position z 128 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="previewZ129" valueReference="534" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ129, the true position z 129 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="previewZ130" valueReference="535" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ130, the true position z 130 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="previewZ131" valueReference="536" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ131, the true position z 131 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="previewZ132" valueReference="537" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ132, the true position z 132 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="previewZ133" valueReference="538" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ133, the true position z 133 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="previewZ134" valueReference="539" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ134, the true position z 134 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="previewZ135" valueReference="540" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ135, the true position z 135 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="previewZ136" valueReference="541" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ136, the true position z 136 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="previewZ137" valueReference="542" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ137, the true position z 137 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="previewZ138" valueReference="543" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ138, the true position z 138 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="previewZ139" valueReference="544" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ139, the true position z 139 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="previewZ140" valueReference="545" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ140, the true position z 140 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="previewZ141" valueReference="546" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ141, the true position z 141 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="previewZ142" valueReference="547" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ142, the true position z 142 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="previewZ143" valueReference="548" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ143, the true position z 143 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="previewZ144" valueReference="549" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ144, the true position z 144 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="previewZ145" valueReference="550" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ145, the true position z 145 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="previewZ146" valueReference="551" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ146, the true position z 146 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="previewZ147" valueReference="552" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ147, the true position z 147 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="previewZ148" valueReference="553" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ148, the true position z 148 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="previewZ149" valueReference="554" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ149, the true position z 149 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="previewZ150" valueReference="555" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ150, the true position z 150 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="previewZ151" valueReference="556" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ151, the true position z 151 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="previewZ152" valueReference="557" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ152, the true position z 152 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="previewZ153" valueReference="558" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ153, the true position z 153 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="previewZ154" valueReference="559" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ154, the true position z 154 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="previewZ155" valueReference="560" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ155, the true position z 155 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="previewZ156" valueReference="561" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ156, the true position z 156 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="previewZ157" valueReference="562" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ157, the true position z 157 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="previewZ158" valueReference="563" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ158, the true position z 158 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="previewZ159" valueReference="564" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ159, the true position z 159 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="previewZ160" valueReference="565" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ160, the true position z 160 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="previewZ161" valueReference="566" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ161, the true position z 161 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="previewZ162" valueReference="567" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ162, the true position z 162 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="previewZ163" valueReference="568" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ163, the true position z 163 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="previewZ164" valueReference="569" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ164, the true position z 164 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="previewZ165" valueReference="570" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ165, the true position z 165 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="previewZ166" valueReference="571" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ166, the true position z 166 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="previewZ167" valueReference="572" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ167, the true position z 167 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="previewZ168" valueReference="573" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ168, the true position z 168 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="previewZ169" valueReference="574" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ169, the true position z 169 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="previewZ170" valueReference="575" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ170, the true position z 170 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="previewZ171" valueReference="576" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ171, the true position z 171 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="previewZ172" valueReference="577" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ172, the true position z 172 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="previewZ173" valueReference="578" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ173, the true position z 173 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="previewZ174" valueReference="579" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ174, the true position z 174 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="previewZ175" valueReference="580" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ175, the true position z 175 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="previewZ176" valueReference="581" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ176, the true position z 176 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="previewZ177" valueReference="582" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ177, the true position z 177 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="previewZ178" valueReference="583" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ178, the true position z 178 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="previewZ179" valueReference="584" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ179, the true position z 179 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="previewZ180" valueReference="585" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ180, the true position z 180 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="previewZ181" valueReference="586" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ181, the true position z 181 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="previewZ182" valueReference="587" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ182, the true position z 182 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="previewZ183" valueReference="588" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ183, the true position z 183 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="previewZ184" valueReference="589" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ184, the true position z 184 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="previewZ185" valueReference="590" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ185, the true position z 185 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="previewZ186" valueReference="591" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ186, the true position z 186 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="previewZ187" valueReference="592" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ187, the true position z 187 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="previewZ188" valueReference="593" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ188, the true position z 188 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="previewZ189" valueReference="594" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ189, the true position z 189 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="previewZ190" valueReference="595" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ190, the true position z 190 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="previewZ191" valueReference="596" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ191, the true position z 191 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="previewZ192" valueReference="597" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ192, the true position z 192 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="previewZ193" valueReference="598" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ193, the true position z 193 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="previewZ194" valueReference="599" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ194, the true position z 194 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="previewZ195" valueReference="600" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ195, the true position z 195 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="previewZ196" valueReference="601" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ196, the true position z 196 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="previewZ197" valueReference="602" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ197, the true position z 197 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="previewZ198" valueReference="603" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ198, the true position z 198 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="previewZ199" valueReference="604" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ199, the true position z 199 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="previewZ200" valueReference="605" causality="input" variability="continuous" description="exact mode: HeartMotion previewZ200, the true position z 200 samples ahead (connect the preview outputs; unused in the other modes)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="estimateX0" valueReference="606" causality="output" variability="continuous" initial="calculated" description="y_est[k+0] (4.3): predicted heartbeat component x 0 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="estimateX1" valueReference="607" causality="output" variability="continuous" initial="calculated" description="y_est[k+1] (4.3): predicted heartbeat component x 1 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="estimateX2" valueReference="608" causality="output" variability="continuous" initial="calculated" description="y_est[k+2] (4.3): predicted heartbeat component x 2 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="estimateX3" valueReference="609" causality="output" variability="continuous" initial="calculated" description="y_est[k+3] (4.3): predicted heartbeat component x 3 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="estimateX4" valueReference="610" causality="output" variability="continuous" initial="calculated" description="y_est[k+4] (4.3): predicted heartbeat component x 4 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="estimateX5" valueReference="611" causality="output" variability="continuous" initial="calculated" description="y_est[k+5] (4.3): predicted heartbeat component x 5 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="estimateX6" valueReference="612" causality="output" variability="continuous" initial="calculated" description="y_est[k+6] (4.3): predicted heartbeat component x 6 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="estimateX7" valueReference="613" causality="output" variability="continuous" initial="calculated" description="y_est[k+7] (4.3): predicted heartbeat component x 7 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="estimateX8" valueReference="614" causality="output" variability="continuous" initial="calculated" description="y_est[k+8] (4.3): predicted heartbeat component x 8 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="estimateX9" valueReference="615" causality="output" variability="continuous" initial="calculated" description="y_est[k+9] (4.3): predicted heartbeat component x 9 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="estimateX10" valueReference="616" causality="output" variability="continuous" initial="calculated" description="y_est[k+10] (4.3): predicted heartbeat component x 10 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="estimateX11" valueReference="617" causality="output" variability="continuous" initial="calculated" description="y_est[k+11] (4.3): predicted heartbeat component x 11 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="estimateX12" valueReference="618" causality="output" variability="continuous" initial="calculated" description="y_est[k+12] (4.3): predicted heartbeat component x 12 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="estimateX13" valueReference="619" causality="output" variability="continuous" initial="calculated" description="y_est[k+13] (4.3): predicted heartbeat component x 13 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="estimateX14" valueReference="620" causality="output" variability="continuous" initial="calculated" description="y_est[k+14] (4.3): predicted heartbeat component x 14 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="estimateX15" valueReference="621" causality="output" variability="continuous" initial="calculated" description="y_est[k+15] (4.3): predicted heartbeat component x 15 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="estimateX16" valueReference="622" causality="output" variability="continuous" initial="calculated" description="y_est[k+16] (4.3): predicted heartbeat component x 16 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="estimateX17" valueReference="623" causality="output" variability="continuous" initial="calculated" description="y_est[k+17] (4.3): predicted heartbeat component x 17 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="estimateX18" valueReference="624" causality="output" variability="continuous" initial="calculated" description="y_est[k+18] (4.3): predicted heartbeat component x 18 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="estimateX19" valueReference="625" causality="output" variability="continuous" initial="calculated" description="y_est[k+19] (4.3): predicted heartbeat component x 19 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="estimateX20" valueReference="626" causality="output" variability="continuous" initial="calculated" description="y_est[k+20] (4.3): predicted heartbeat component x 20 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="estimateX21" valueReference="627" causality="output" variability="continuous" initial="calculated" description="y_est[k+21] (4.3): predicted heartbeat component x 21 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="estimateX22" valueReference="628" causality="output" variability="continuous" initial="calculated" description="y_est[k+22] (4.3): predicted heartbeat component x 22 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="estimateX23" valueReference="629" causality="output" variability="continuous" initial="calculated" description="y_est[k+23] (4.3): predicted heartbeat component x 23 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="estimateX24" valueReference="630" causality="output" variability="continuous" initial="calculated" description="y_est[k+24] (4.3): predicted heartbeat component x 24 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="estimateX25" valueReference="631" causality="output" variability="continuous" initial="calculated" description="y_est[k+25] (4.3): predicted heartbeat component x 25 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="estimateX26" valueReference="632" causality="output" variability="continuous" initial="calculated" description="y_est[k+26] (4.3): predicted heartbeat component x 26 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="estimateX27" valueReference="633" causality="output" variability="continuous" initial="calculated" description="y_est[k+27] (4.3): predicted heartbeat component x 27 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="estimateX28" valueReference="634" causality="output" variability="continuous" initial="calculated" description="y_est[k+28] (4.3): predicted heartbeat component x 28 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="estimateX29" valueReference="635" causality="output" variability="continuous" initial="calculated" description="y_est[k+29] (4.3): predicted heartbeat component x 29 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="estimateX30" valueReference="636" causality="output" variability="continuous" initial="calculated" description="y_est[k+30] (4.3): predicted heartbeat component x 30 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="estimateX31" valueReference="637" causality="output" variability="continuous" initial="calculated" description="y_est[k+31] (4.3): predicted heartbeat component x 31 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="estimateX32" valueReference="638" causality="output" variability="continuous" initial="calculated" description="y_est[k+32] (4.3): predicted heartbeat component x 32 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="estimateX33" valueReference="639" causality="output" variability="continuous" initial="calculated" description="y_est[k+33] (4.3): predicted heartbeat component x 33 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="estimateX34" valueReference="640" causality="output" variability="continuous" initial="calculated" description="y_est[k+34] (4.3): predicted heartbeat component x 34 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="estimateX35" valueReference="641" causality="output" variability="continuous" initial="calculated" description="y_est[k+35] (4.3): predicted heartbeat component x 35 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="estimateX36" valueReference="642" causality="output" variability="continuous" initial="calculated" description="y_est[k+36] (4.3): predicted heartbeat component x 36 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="estimateX37" valueReference="643" causality="output" variability="continuous" initial="calculated" description="y_est[k+37] (4.3): predicted heartbeat component x 37 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="estimateX38" valueReference="644" causality="output" variability="continuous" initial="calculated" description="y_est[k+38] (4.3): predicted heartbeat component x 38 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="estimateX39" valueReference="645" causality="output" variability="continuous" initial="calculated" description="y_est[k+39] (4.3): predicted heartbeat component x 39 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="estimateX40" valueReference="646" causality="output" variability="continuous" initial="calculated" description="y_est[k+40] (4.3): predicted heartbeat component x 40 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="estimateX41" valueReference="647" causality="output" variability="continuous" initial="calculated" description="y_est[k+41] (4.3): predicted heartbeat component x 41 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="estimateX42" valueReference="648" causality="output" variability="continuous" initial="calculated" description="y_est[k+42] (4.3): predicted heartbeat component x 42 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="estimateX43" valueReference="649" causality="output" variability="continuous" initial="calculated" description="y_est[k+43] (4.3): predicted heartbeat component x 43 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="estimateX44" valueReference="650" causality="output" variability="continuous" initial="calculated" description="y_est[k+44] (4.3): predicted heartbeat component x 44 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="estimateX45" valueReference="651" causality="output" variability="continuous" initial="calculated" description="y_est[k+45] (4.3): predicted heartbeat component x 45 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="estimateX46" valueReference="652" causality="output" variability="continuous" initial="calculated" description="y_est[k+46] (4.3): predicted heartbeat component x 46 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="estimateX47" valueReference="653" causality="output" variability="continuous" initial="calculated" description="y_est[k+47] (4.3): predicted heartbeat component x 47 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="estimateX48" valueReference="654" causality="output" variability="continuous" initial="calculated" description="y_est[k+48] (4.3): predicted heartbeat component x 48 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="estimateX49" valueReference="655" causality="output" variability="continuous" initial="calculated" description="y_est[k+49] (4.3): predicted heartbeat component x 49 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="estimateX50" valueReference="656" causality="output" variability="continuous" initial="calculated" description="y_est[k+50] (4.3): predicted heartbeat component x 50 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="estimateX51" valueReference="657" causality="output" variability="continuous" initial="calculated" description="y_est[k+51] (4.3): predicted heartbeat component x 51 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="estimateX52" valueReference="658" causality="output" variability="continuous" initial="calculated" description="y_est[k+52] (4.3): predicted heartbeat component x 52 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="estimateX53" valueReference="659" causality="output" variability="continuous" initial="calculated" description="y_est[k+53] (4.3): predicted heartbeat component x 53 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="estimateX54" valueReference="660" causality="output" variability="continuous" initial="calculated" description="y_est[k+54] (4.3): predicted heartbeat component x 54 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="estimateX55" valueReference="661" causality="output" variability="continuous" initial="calculated" description="y_est[k+55] (4.3): predicted heartbeat component x 55 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="estimateX56" valueReference="662" causality="output" variability="continuous" initial="calculated" description="y_est[k+56] (4.3): predicted heartbeat component x 56 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="estimateX57" valueReference="663" causality="output" variability="continuous" initial="calculated" description="y_est[k+57] (4.3): predicted heartbeat component x 57 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="estimateX58" valueReference="664" causality="output" variability="continuous" initial="calculated" description="y_est[k+58] (4.3): predicted heartbeat component x 58 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="estimateX59" valueReference="665" causality="output" variability="continuous" initial="calculated" description="y_est[k+59] (4.3): predicted heartbeat component x 59 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="estimateX60" valueReference="666" causality="output" variability="continuous" initial="calculated" description="y_est[k+60] (4.3): predicted heartbeat component x 60 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="estimateX61" valueReference="667" causality="output" variability="continuous" initial="calculated" description="y_est[k+61] (4.3): predicted heartbeat component x 61 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="estimateX62" valueReference="668" causality="output" variability="continuous" initial="calculated" description="y_est[k+62] (4.3): predicted heartbeat component x 62 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="estimateX63" valueReference="669" causality="output" variability="continuous" initial="calculated" description="y_est[k+63] (4.3): predicted heartbeat component x 63 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="estimateX64" valueReference="670" causality="output" variability="continuous" initial="calculated" description="y_est[k+64] (4.3): predicted heartbeat component x 64 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="estimateX65" valueReference="671" causality="output" variability="continuous" initial="calculated" description="y_est[k+65] (4.3): predicted heartbeat component x 65 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="estimateX66" valueReference="672" causality="output" variability="continuous" initial="calculated" description="y_est[k+66] (4.3): predicted heartbeat component x 66 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="estimateX67" valueReference="673" causality="output" variability="continuous" initial="calculated" description="y_est[k+67] (4.3): predicted heartbeat component x 67 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="estimateX68" valueReference="674" causality="output" variability="continuous" initial="calculated" description="y_est[k+68] (4.3): predicted heartbeat component x 68 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="estimateX69" valueReference="675" causality="output" variability="continuous" initial="calculated" description="y_est[k+69] (4.3): predicted heartbeat component x 69 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="estimateX70" valueReference="676" causality="output" variability="continuous" initial="calculated" description="y_est[k+70] (4.3): predicted heartbeat component x 70 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="estimateX71" valueReference="677" causality="output" variability="continuous" initial="calculated" description="y_est[k+71] (4.3): predicted heartbeat component x 71 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="estimateX72" valueReference="678" causality="output" variability="continuous" initial="calculated" description="y_est[k+72] (4.3): predicted heartbeat component x 72 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="estimateX73" valueReference="679" causality="output" variability="continuous" initial="calculated" description="y_est[k+73] (4.3): predicted heartbeat component x 73 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="estimateX74" valueReference="680" causality="output" variability="continuous" initial="calculated" description="y_est[k+74] (4.3): predicted heartbeat component x 74 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="estimateX75" valueReference="681" causality="output" variability="continuous" initial="calculated" description="y_est[k+75] (4.3): predicted heartbeat component x 75 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="estimateX76" valueReference="682" causality="output" variability="continuous" initial="calculated" description="y_est[k+76] (4.3): predicted heartbeat component x 76 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="estimateX77" valueReference="683" causality="output" variability="continuous" initial="calculated" description="y_est[k+77] (4.3): predicted heartbeat component x 77 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="estimateX78" valueReference="684" causality="output" variability="continuous" initial="calculated" description="y_est[k+78] (4.3): predicted heartbeat component x 78 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="estimateX79" valueReference="685" causality="output" variability="continuous" initial="calculated" description="y_est[k+79] (4.3): predicted heartbeat component x 79 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="estimateX80" valueReference="686" causality="output" variability="continuous" initial="calculated" description="y_est[k+80] (4.3): predicted heartbeat component x 80 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="estimateX81" valueReference="687" causality="output" variability="continuous" initial="calculated" description="y_est[k+81] (4.3): predicted heartbeat component x 81 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="estimateX82" valueReference="688" causality="output" variability="continuous" initial="calculated" description="y_est[k+82] (4.3): predicted heartbeat component x 82 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="estimateX83" valueReference="689" causality="output" variability="continuous" initial="calculated" description="y_est[k+83] (4.3): predicted heartbeat component x 83 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="estimateX84" valueReference="690" causality="output" variability="continuous" initial="calculated" description="y_est[k+84] (4.3): predicted heartbeat component x 84 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="estimateX85" valueReference="691" causality="output" variability="continuous" initial="calculated" description="y_est[k+85] (4.3): predicted heartbeat component x 85 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="estimateX86" valueReference="692" causality="output" variability="continuous" initial="calculated" description="y_est[k+86] (4.3): predicted heartbeat component x 86 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="estimateX87" valueReference="693" causality="output" variability="continuous" initial="calculated" description="y_est[k+87] (4.3): predicted heartbeat component x 87 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="estimateX88" valueReference="694" causality="output" variability="continuous" initial="calculated" description="y_est[k+88] (4.3): predicted heartbeat component x 88 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="estimateX89" valueReference="695" causality="output" variability="continuous" initial="calculated" description="y_est[k+89] (4.3): predicted heartbeat component x 89 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="estimateX90" valueReference="696" causality="output" variability="continuous" initial="calculated" description="y_est[k+90] (4.3): predicted heartbeat component x 90 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="estimateX91" valueReference="697" causality="output" variability="continuous" initial="calculated" description="y_est[k+91] (4.3): predicted heartbeat component x 91 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="estimateX92" valueReference="698" causality="output" variability="continuous" initial="calculated" description="y_est[k+92] (4.3): predicted heartbeat component x 92 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="estimateX93" valueReference="699" causality="output" variability="continuous" initial="calculated" description="y_est[k+93] (4.3): predicted heartbeat component x 93 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="estimateX94" valueReference="700" causality="output" variability="continuous" initial="calculated" description="y_est[k+94] (4.3): predicted heartbeat component x 94 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="estimateX95" valueReference="701" causality="output" variability="continuous" initial="calculated" description="y_est[k+95] (4.3): predicted heartbeat component x 95 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="estimateX96" valueReference="702" causality="output" variability="continuous" initial="calculated" description="y_est[k+96] (4.3): predicted heartbeat component x 96 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="estimateX97" valueReference="703" causality="output" variability="continuous" initial="calculated" description="y_est[k+97] (4.3): predicted heartbeat component x 97 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="estimateX98" valueReference="704" causality="output" variability="continuous" initial="calculated" description="y_est[k+98] (4.3): predicted heartbeat component x 98 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="estimateX99" valueReference="705" causality="output" variability="continuous" initial="calculated" description="y_est[k+99] (4.3): predicted heartbeat component x 99 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="estimateX100" valueReference="706" causality="output" variability="continuous" initial="calculated" description="y_est[k+100] (4.3): predicted heartbeat component x 100 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="estimateX101" valueReference="707" causality="output" variability="continuous" initial="calculated" description="y_est[k+101] (4.3): predicted heartbeat component x 101 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="estimateX102" valueReference="708" causality="output" variability="continuous" initial="calculated" description="y_est[k+102] (4.3): predicted heartbeat component x 102 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="estimateX103" valueReference="709" causality="output" variability="continuous" initial="calculated" description="y_est[k+103] (4.3): predicted heartbeat component x 103 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="estimateX104" valueReference="710" causality="output" variability="continuous" initial="calculated" description="y_est[k+104] (4.3): predicted heartbeat component x 104 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="estimateX105" valueReference="711" causality="output" variability="continuous" initial="calculated" description="y_est[k+105] (4.3): predicted heartbeat component x 105 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="estimateX106" valueReference="712" causality="output" variability="continuous" initial="calculated" description="y_est[k+106] (4.3): predicted heartbeat component x 106 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="estimateX107" valueReference="713" causality="output" variability="continuous" initial="calculated" description="y_est[k+107] (4.3): predicted heartbeat component x 107 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="estimateX108" valueReference="714" causality="output" variability="continuous" initial="calculated" description="y_est[k+108] (4.3): predicted heartbeat component x 108 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="estimateX109" valueReference="715" causality="output" variability="continuous" initial="calculated" description="y_est[k+109] (4.3): predicted heartbeat component x 109 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="estimateX110" valueReference="716" causality="output" variability="continuous" initial="calculated" description="y_est[k+110] (4.3): predicted heartbeat component x 110 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="estimateX111" valueReference="717" causality="output" variability="continuous" initial="calculated" description="y_est[k+111] (4.3): predicted heartbeat component x 111 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="estimateX112" valueReference="718" causality="output" variability="continuous" initial="calculated" description="y_est[k+112] (4.3): predicted heartbeat component x 112 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="estimateX113" valueReference="719" causality="output" variability="continuous" initial="calculated" description="y_est[k+113] (4.3): predicted heartbeat component x 113 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="estimateX114" valueReference="720" causality="output" variability="continuous" initial="calculated" description="y_est[k+114] (4.3): predicted heartbeat component x 114 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="estimateX115" valueReference="721" causality="output" variability="continuous" initial="calculated" description="y_est[k+115] (4.3): predicted heartbeat component x 115 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="estimateX116" valueReference="722" causality="output" variability="continuous" initial="calculated" description="y_est[k+116] (4.3): predicted heartbeat component x 116 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="estimateX117" valueReference="723" causality="output" variability="continuous" initial="calculated" description="y_est[k+117] (4.3): predicted heartbeat component x 117 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="estimateX118" valueReference="724" causality="output" variability="continuous" initial="calculated" description="y_est[k+118] (4.3): predicted heartbeat component x 118 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="estimateX119" valueReference="725" causality="output" variability="continuous" initial="calculated" description="y_est[k+119] (4.3): predicted heartbeat component x 119 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="estimateX120" valueReference="726" causality="output" variability="continuous" initial="calculated" description="y_est[k+120] (4.3): predicted heartbeat component x 120 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="estimateX121" valueReference="727" causality="output" variability="continuous" initial="calculated" description="y_est[k+121] (4.3): predicted heartbeat component x 121 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="estimateX122" valueReference="728" causality="output" variability="continuous" initial="calculated" description="y_est[k+122] (4.3): predicted heartbeat component x 122 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="estimateX123" valueReference="729" causality="output" variability="continuous" initial="calculated" description="y_est[k+123] (4.3): predicted heartbeat component x 123 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="estimateX124" valueReference="730" causality="output" variability="continuous" initial="calculated" description="y_est[k+124] (4.3): predicted heartbeat component x 124 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="estimateX125" valueReference="731" causality="output" variability="continuous" initial="calculated" description="y_est[k+125] (4.3): predicted heartbeat component x 125 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="estimateX126" valueReference="732" causality="output" variability="continuous" initial="calculated" description="y_est[k+126] (4.3): predicted heartbeat component x 126 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="estimateX127" valueReference="733" causality="output" variability="continuous" initial="calculated" description="y_est[k+127] (4.3): predicted heartbeat component x 127 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="estimateX128" valueReference="734" causality="output" variability="continuous" initial="calculated" description="y_est[k+128] (4.3): predicted heartbeat component x 128 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="estimateX129" valueReference="735" causality="output" variability="continuous" initial="calculated" description="y_est[k+129] (4.3): predicted heartbeat component x 129 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="estimateX130" valueReference="736" causality="output" variability="continuous" initial="calculated" description="y_est[k+130] (4.3): predicted heartbeat component x 130 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="estimateX131" valueReference="737" causality="output" variability="continuous" initial="calculated" description="y_est[k+131] (4.3): predicted heartbeat component x 131 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="estimateX132" valueReference="738" causality="output" variability="continuous" initial="calculated" description="y_est[k+132] (4.3): predicted heartbeat component x 132 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="estimateX133" valueReference="739" causality="output" variability="continuous" initial="calculated" description="y_est[k+133] (4.3): predicted heartbeat component x 133 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="estimateX134" valueReference="740" causality="output" variability="continuous" initial="calculated" description="y_est[k+134] (4.3): predicted heartbeat component x 134 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="estimateX135" valueReference="741" causality="output" variability="continuous" initial="calculated" description="y_est[k+135] (4.3): predicted heartbeat component x 135 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="estimateX136" valueReference="742" causality="output" variability="continuous" initial="calculated" description="y_est[k+136] (4.3): predicted heartbeat component x 136 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="estimateX137" valueReference="743" causality="output" variability="continuous" initial="calculated" description="y_est[k+137] (4.3): predicted heartbeat component x 137 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="estimateX138" valueReference="744" causality="output" variability="continuous" initial="calculated" description="y_est[k+138] (4.3): predicted heartbeat component x 138 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="estimateX139" valueReference="745" causality="output" variability="continuous" initial="calculated" description="y_est[k+139] (4.3): predicted heartbeat component x 139 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="estimateX140" valueReference="746" causality="output" variability="continuous" initial="calculated" description="y_est[k+140] (4.3): predicted heartbeat component x 140 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="estimateX141" valueReference="747" causality="output" variability="continuous" initial="calculated" description="y_est[k+141] (4.3): predicted heartbeat component x 141 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="estimateX142" valueReference="748" causality="output" variability="continuous" initial="calculated" description="y_est[k+142] (4.3): predicted heartbeat component x 142 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="estimateX143" valueReference="749" causality="output" variability="continuous" initial="calculated" description="y_est[k+143] (4.3): predicted heartbeat component x 143 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="estimateX144" valueReference="750" causality="output" variability="continuous" initial="calculated" description="y_est[k+144] (4.3): predicted heartbeat component x 144 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="estimateX145" valueReference="751" causality="output" variability="continuous" initial="calculated" description="y_est[k+145] (4.3): predicted heartbeat component x 145 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="estimateX146" valueReference="752" causality="output" variability="continuous" initial="calculated" description="y_est[k+146] (4.3): predicted heartbeat component x 146 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="estimateX147" valueReference="753" causality="output" variability="continuous" initial="calculated" description="y_est[k+147] (4.3): predicted heartbeat component x 147 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="estimateX148" valueReference="754" causality="output" variability="continuous" initial="calculated" description="y_est[k+148] (4.3): predicted heartbeat component x 148 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="estimateX149" valueReference="755" causality="output" variability="continuous" initial="calculated" description="y_est[k+149] (4.3): predicted heartbeat component x 149 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="estimateX150" valueReference="756" causality="output" variability="continuous" initial="calculated" description="y_est[k+150] (4.3): predicted heartbeat component x 150 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="estimateX151" valueReference="757" causality="output" variability="continuous" initial="calculated" description="y_est[k+151] (4.3): predicted heartbeat component x 151 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="estimateX152" valueReference="758" causality="output" variability="continuous" initial="calculated" description="y_est[k+152] (4.3): predicted heartbeat component x 152 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="estimateX153" valueReference="759" causality="output" variability="continuous" initial="calculated" description="y_est[k+153] (4.3): predicted heartbeat component x 153 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="estimateX154" valueReference="760" causality="output" variability="continuous" initial="calculated" description="y_est[k+154] (4.3): predicted heartbeat component x 154 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="estimateX155" valueReference="761" causality="output" variability="continuous" initial="calculated" description="y_est[k+155] (4.3): predicted heartbeat component x 155 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="estimateX156" valueReference="762" causality="output" variability="continuous" initial="calculated" description="y_est[k+156] (4.3): predicted heartbeat component x 156 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="estimateX157" valueReference="763" causality="output" variability="continuous" initial="calculated" description="y_est[k+157] (4.3): predicted heartbeat component x 157 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="estimateX158" valueReference="764" causality="output" variability="continuous" initial="calculated" description="y_est[k+158] (4.3): predicted heartbeat component x 158 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="estimateX159" valueReference="765" causality="output" variability="continuous" initial="calculated" description="y_est[k+159] (4.3): predicted heartbeat component x 159 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="estimateX160" valueReference="766" causality="output" variability="continuous" initial="calculated" description="y_est[k+160] (4.3): predicted heartbeat component x 160 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="estimateX161" valueReference="767" causality="output" variability="continuous" initial="calculated" description="y_est[k+161] (4.3): predicted heartbeat component x 161 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="estimateX162" valueReference="768" causality="output" variability="continuous" initial="calculated" description="y_est[k+162] (4.3): predicted heartbeat component x 162 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="estimateX163" valueReference="769" causality="output" variability="continuous" initial="calculated" description="y_est[k+163] (4.3): predicted heartbeat component x 163 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="estimateX164" valueReference="770" causality="output" variability="continuous" initial="calculated" description="y_est[k+164] (4.3): predicted heartbeat component x 164 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="estimateX165" valueReference="771" causality="output" variability="continuous" initial="calculated" description="y_est[k+165] (4.3): predicted heartbeat component x 165 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="estimateX166" valueReference="772" causality="output" variability="continuous" initial="calculated" description="y_est[k+166] (4.3): predicted heartbeat component x 166 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="estimateX167" valueReference="773" causality="output" variability="continuous" initial="calculated" description="y_est[k+167] (4.3): predicted heartbeat component x 167 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="estimateX168" valueReference="774" causality="output" variability="continuous" initial="calculated" description="y_est[k+168] (4.3): predicted heartbeat component x 168 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="estimateX169" valueReference="775" causality="output" variability="continuous" initial="calculated" description="y_est[k+169] (4.3): predicted heartbeat component x 169 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="estimateX170" valueReference="776" causality="output" variability="continuous" initial="calculated" description="y_est[k+170] (4.3): predicted heartbeat component x 170 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="estimateX171" valueReference="777" causality="output" variability="continuous" initial="calculated" description="y_est[k+171] (4.3): predicted heartbeat component x 171 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="estimateX172" valueReference="778" causality="output" variability="continuous" initial="calculated" description="y_est[k+172] (4.3): predicted heartbeat component x 172 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="estimateX173" valueReference="779" causality="output" variability="continuous" initial="calculated" description="y_est[k+173] (4.3): predicted heartbeat component x 173 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="estimateX174" valueReference="780" causality="output" variability="continuous" initial="calculated" description="y_est[k+174] (4.3): predicted heartbeat component x 174 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="estimateX175" valueReference="781" causality="output" variability="continuous" initial="calculated" description="y_est[k+175] (4.3): predicted heartbeat component x 175 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 783 -->
    <ScalarVariable name="estimateX176" valueReference="782" causality="output" variability="continuous" initial="calculated" description="y_est[k+176] (4.3): predicted heartbeat component x 176 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 784 -->
    <ScalarVariable name="estimateX177" valueReference="783" causality="output" variability="continuous" initial="calculated" description="y_est[k+177] (4.3): predicted heartbeat component x 177 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 785 -->
    <ScalarVariable name="estimateX178" valueReference="784" causality="output" variability="continuous" initial="calculated" description="y_est[k+178] (4.3): predicted heartbeat component x 178 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 786 -->
    <ScalarVariable name="estimateX179" valueReference="785" causality="output" variability="continuous" initial="calculated" description="y_est[k+179] (4.3): predicted heartbeat component x 179 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 787 -->
    <ScalarVariable name="estimateX180" valueReference="786" causality="output" variability="continuous" initial="calculated" description="y_est[k+180] (4.3): predicted heartbeat component x 180 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 788 -->
    <ScalarVariable name="estimateX181" valueReference="787" causality="output" variability="continuous" initial="calculated" description="y_est[k+181] (4.3): predicted heartbeat component x 181 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 789 -->
    <ScalarVariable name="estimateX182" valueReference="788" causality="output" variability="continuous" initial="calculated" description="y_est[k+182] (4.3): predicted heartbeat component x 182 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 790 -->
    <ScalarVariable name="estimateX183" valueReference="789" causality="output" variability="continuous" initial="calculated" description="y_est[k+183] (4.3): predicted heartbeat component x 183 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 791 -->
    <ScalarVariable name="estimateX184" valueReference="790" causality="output" variability="continuous" initial="calculated" description="y_est[k+184] (4.3): predicted heartbeat component x 184 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 792 -->
    <ScalarVariable name="estimateX185" valueReference="791" causality="output" variability="continuous" initial="calculated" description="y_est[k+185] (4.3): predicted heartbeat component x 185 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 793 -->
    <ScalarVariable name="estimateX186" valueReference="792" causality="output" variability="continuous" initial="calculated" description="y_est[k+186] (4.3): predicted heartbeat component x 186 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 794 -->
    <ScalarVariable name="estimateX187" valueReference="793" causality="output" variability="continuous" initial="calculated" description="y_est[k+187] (4.3): predicted heartbeat component x 187 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 795 -->
    <ScalarVariable name="estimateX188" valueReference="794" causality="output" variability="continuous" initial="calculated" description="y_est[k+188] (4.3): predicted heartbeat component x 188 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 796 -->
    <ScalarVariable name="estimateX189" valueReference="795" causality="output" variability="continuous" initial="calculated" description="y_est[k+189] (4.3): predicted heartbeat component x 189 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 797 -->
    <ScalarVariable name="estimateX190" valueReference="796" causality="output" variability="continuous" initial="calculated" description="y_est[k+190] (4.3): predicted heartbeat component x 190 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 798 -->
    <ScalarVariable name="estimateX191" valueReference="797" causality="output" variability="continuous" initial="calculated" description="y_est[k+191] (4.3): predicted heartbeat component x 191 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 799 -->
    <ScalarVariable name="estimateX192" valueReference="798" causality="output" variability="continuous" initial="calculated" description="y_est[k+192] (4.3): predicted heartbeat component x 192 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 800 -->
    <ScalarVariable name="estimateX193" valueReference="799" causality="output" variability="continuous" initial="calculated" description="y_est[k+193] (4.3): predicted heartbeat component x 193 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 801 -->
    <ScalarVariable name="estimateX194" valueReference="800" causality="output" variability="continuous" initial="calculated" description="y_est[k+194] (4.3): predicted heartbeat component x 194 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 802 -->
    <ScalarVariable name="estimateX195" valueReference="801" causality="output" variability="continuous" initial="calculated" description="y_est[k+195] (4.3): predicted heartbeat component x 195 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 803 -->
    <ScalarVariable name="estimateX196" valueReference="802" causality="output" variability="continuous" initial="calculated" description="y_est[k+196] (4.3): predicted heartbeat component x 196 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 804 -->
    <ScalarVariable name="estimateX197" valueReference="803" causality="output" variability="continuous" initial="calculated" description="y_est[k+197] (4.3): predicted heartbeat component x 197 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 805 -->
    <ScalarVariable name="estimateX198" valueReference="804" causality="output" variability="continuous" initial="calculated" description="y_est[k+198] (4.3): predicted heartbeat component x 198 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 806 -->
    <ScalarVariable name="estimateX199" valueReference="805" causality="output" variability="continuous" initial="calculated" description="y_est[k+199] (4.3): predicted heartbeat component x 199 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 807 -->
    <ScalarVariable name="estimateX200" valueReference="806" causality="output" variability="continuous" initial="calculated" description="y_est[k+200] (4.3): predicted heartbeat component x 200 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 808 -->
    <ScalarVariable name="estimateY0" valueReference="807" causality="output" variability="continuous" initial="calculated" description="y_est[k+0] (4.3): predicted heartbeat component y 0 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 809 -->
    <ScalarVariable name="estimateY1" valueReference="808" causality="output" variability="continuous" initial="calculated" description="y_est[k+1] (4.3): predicted heartbeat component y 1 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 810 -->
    <ScalarVariable name="estimateY2" valueReference="809" causality="output" variability="continuous" initial="calculated" description="y_est[k+2] (4.3): predicted heartbeat component y 2 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 811 -->
    <ScalarVariable name="estimateY3" valueReference="810" causality="output" variability="continuous" initial="calculated" description="y_est[k+3] (4.3): predicted heartbeat component y 3 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 812 -->
    <ScalarVariable name="estimateY4" valueReference="811" causality="output" variability="continuous" initial="calculated" description="y_est[k+4] (4.3): predicted heartbeat component y 4 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 813 -->
    <ScalarVariable name="estimateY5" valueReference="812" causality="output" variability="continuous" initial="calculated" description="y_est[k+5] (4.3): predicted heartbeat component y 5 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 814 -->
    <ScalarVariable name="estimateY6" valueReference="813" causality="output" variability="continuous" initial="calculated" description="y_est[k+6] (4.3): predicted heartbeat component y 6 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 815 -->
    <ScalarVariable name="estimateY7" valueReference="814" causality="output" variability="continuous" initial="calculated" description="y_est[k+7] (4.3): predicted heartbeat component y 7 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 816 -->
    <ScalarVariable name="estimateY8" valueReference="815" causality="output" variability="continuous" initial="calculated" description="y_est[k+8] (4.3): predicted heartbeat component y 8 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 817 -->
    <ScalarVariable name="estimateY9" valueReference="816" causality="output" variability="continuous" initial="calculated" description="y_est[k+9] (4.3): predicted heartbeat component y 9 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 818 -->
    <ScalarVariable name="estimateY10" valueReference="817" causality="output" variability="continuous" initial="calculated" description="y_est[k+10] (4.3): predicted heartbeat component y 10 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 819 -->
    <ScalarVariable name="estimateY11" valueReference="818" causality="output" variability="continuous" initial="calculated" description="y_est[k+11] (4.3): predicted heartbeat component y 11 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 820 -->
    <ScalarVariable name="estimateY12" valueReference="819" causality="output" variability="continuous" initial="calculated" description="y_est[k+12] (4.3): predicted heartbeat component y 12 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 821 -->
    <ScalarVariable name="estimateY13" valueReference="820" causality="output" variability="continuous" initial="calculated" description="y_est[k+13] (4.3): predicted heartbeat component y 13 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 822 -->
    <ScalarVariable name="estimateY14" valueReference="821" causality="output" variability="continuous" initial="calculated" description="y_est[k+14] (4.3): predicted heartbeat component y 14 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 823 -->
    <ScalarVariable name="estimateY15" valueReference="822" causality="output" variability="continuous" initial="calculated" description="y_est[k+15] (4.3): predicted heartbeat component y 15 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 824 -->
    <ScalarVariable name="estimateY16" valueReference="823" causality="output" variability="continuous" initial="calculated" description="y_est[k+16] (4.3): predicted heartbeat component y 16 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 825 -->
    <ScalarVariable name="estimateY17" valueReference="824" causality="output" variability="continuous" initial="calculated" description="y_est[k+17] (4.3): predicted heartbeat component y 17 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 826 -->
    <ScalarVariable name="estimateY18" valueReference="825" causality="output" variability="continuous" initial="calculated" description="y_est[k+18] (4.3): predicted heartbeat component y 18 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 827 -->
    <ScalarVariable name="estimateY19" valueReference="826" causality="output" variability="continuous" initial="calculated" description="y_est[k+19] (4.3): predicted heartbeat component y 19 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 828 -->
    <ScalarVariable name="estimateY20" valueReference="827" causality="output" variability="continuous" initial="calculated" description="y_est[k+20] (4.3): predicted heartbeat component y 20 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 829 -->
    <ScalarVariable name="estimateY21" valueReference="828" causality="output" variability="continuous" initial="calculated" description="y_est[k+21] (4.3): predicted heartbeat component y 21 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 830 -->
    <ScalarVariable name="estimateY22" valueReference="829" causality="output" variability="continuous" initial="calculated" description="y_est[k+22] (4.3): predicted heartbeat component y 22 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 831 -->
    <ScalarVariable name="estimateY23" valueReference="830" causality="output" variability="continuous" initial="calculated" description="y_est[k+23] (4.3): predicted heartbeat component y 23 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 832 -->
    <ScalarVariable name="estimateY24" valueReference="831" causality="output" variability="continuous" initial="calculated" description="y_est[k+24] (4.3): predicted heartbeat component y 24 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 833 -->
    <ScalarVariable name="estimateY25" valueReference="832" causality="output" variability="continuous" initial="calculated" description="y_est[k+25] (4.3): predicted heartbeat component y 25 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 834 -->
    <ScalarVariable name="estimateY26" valueReference="833" causality="output" variability="continuous" initial="calculated" description="y_est[k+26] (4.3): predicted heartbeat component y 26 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 835 -->
    <ScalarVariable name="estimateY27" valueReference="834" causality="output" variability="continuous" initial="calculated" description="y_est[k+27] (4.3): predicted heartbeat component y 27 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 836 -->
    <ScalarVariable name="estimateY28" valueReference="835" causality="output" variability="continuous" initial="calculated" description="y_est[k+28] (4.3): predicted heartbeat component y 28 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 837 -->
    <ScalarVariable name="estimateY29" valueReference="836" causality="output" variability="continuous" initial="calculated" description="y_est[k+29] (4.3): predicted heartbeat component y 29 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 838 -->
    <ScalarVariable name="estimateY30" valueReference="837" causality="output" variability="continuous" initial="calculated" description="y_est[k+30] (4.3): predicted heartbeat component y 30 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 839 -->
    <ScalarVariable name="estimateY31" valueReference="838" causality="output" variability="continuous" initial="calculated" description="y_est[k+31] (4.3): predicted heartbeat component y 31 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 840 -->
    <ScalarVariable name="estimateY32" valueReference="839" causality="output" variability="continuous" initial="calculated" description="y_est[k+32] (4.3): predicted heartbeat component y 32 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 841 -->
    <ScalarVariable name="estimateY33" valueReference="840" causality="output" variability="continuous" initial="calculated" description="y_est[k+33] (4.3): predicted heartbeat component y 33 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 842 -->
    <ScalarVariable name="estimateY34" valueReference="841" causality="output" variability="continuous" initial="calculated" description="y_est[k+34] (4.3): predicted heartbeat component y 34 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 843 -->
    <ScalarVariable name="estimateY35" valueReference="842" causality="output" variability="continuous" initial="calculated" description="y_est[k+35] (4.3): predicted heartbeat component y 35 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 844 -->
    <ScalarVariable name="estimateY36" valueReference="843" causality="output" variability="continuous" initial="calculated" description="y_est[k+36] (4.3): predicted heartbeat component y 36 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 845 -->
    <ScalarVariable name="estimateY37" valueReference="844" causality="output" variability="continuous" initial="calculated" description="y_est[k+37] (4.3): predicted heartbeat component y 37 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 846 -->
    <ScalarVariable name="estimateY38" valueReference="845" causality="output" variability="continuous" initial="calculated" description="y_est[k+38] (4.3): predicted heartbeat component y 38 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 847 -->
    <ScalarVariable name="estimateY39" valueReference="846" causality="output" variability="continuous" initial="calculated" description="y_est[k+39] (4.3): predicted heartbeat component y 39 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 848 -->
    <ScalarVariable name="estimateY40" valueReference="847" causality="output" variability="continuous" initial="calculated" description="y_est[k+40] (4.3): predicted heartbeat component y 40 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 849 -->
    <ScalarVariable name="estimateY41" valueReference="848" causality="output" variability="continuous" initial="calculated" description="y_est[k+41] (4.3): predicted heartbeat component y 41 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 850 -->
    <ScalarVariable name="estimateY42" valueReference="849" causality="output" variability="continuous" initial="calculated" description="y_est[k+42] (4.3): predicted heartbeat component y 42 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 851 -->
    <ScalarVariable name="estimateY43" valueReference="850" causality="output" variability="continuous" initial="calculated" description="y_est[k+43] (4.3): predicted heartbeat component y 43 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 852 -->
    <ScalarVariable name="estimateY44" valueReference="851" causality="output" variability="continuous" initial="calculated" description="y_est[k+44] (4.3): predicted heartbeat component y 44 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 853 -->
    <ScalarVariable name="estimateY45" valueReference="852" causality="output" variability="continuous" initial="calculated" description="y_est[k+45] (4.3): predicted heartbeat component y 45 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 854 -->
    <ScalarVariable name="estimateY46" valueReference="853" causality="output" variability="continuous" initial="calculated" description="y_est[k+46] (4.3): predicted heartbeat component y 46 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 855 -->
    <ScalarVariable name="estimateY47" valueReference="854" causality="output" variability="continuous" initial="calculated" description="y_est[k+47] (4.3): predicted heartbeat component y 47 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 856 -->
    <ScalarVariable name="estimateY48" valueReference="855" causality="output" variability="continuous" initial="calculated" description="y_est[k+48] (4.3): predicted heartbeat component y 48 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 857 -->
    <ScalarVariable name="estimateY49" valueReference="856" causality="output" variability="continuous" initial="calculated" description="y_est[k+49] (4.3): predicted heartbeat component y 49 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 858 -->
    <ScalarVariable name="estimateY50" valueReference="857" causality="output" variability="continuous" initial="calculated" description="y_est[k+50] (4.3): predicted heartbeat component y 50 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 859 -->
    <ScalarVariable name="estimateY51" valueReference="858" causality="output" variability="continuous" initial="calculated" description="y_est[k+51] (4.3): predicted heartbeat component y 51 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 860 -->
    <ScalarVariable name="estimateY52" valueReference="859" causality="output" variability="continuous" initial="calculated" description="y_est[k+52] (4.3): predicted heartbeat component y 52 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 861 -->
    <ScalarVariable name="estimateY53" valueReference="860" causality="output" variability="continuous" initial="calculated" description="y_est[k+53] (4.3): predicted heartbeat component y 53 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 862 -->
    <ScalarVariable name="estimateY54" valueReference="861" causality="output" variability="continuous" initial="calculated" description="y_est[k+54] (4.3): predicted heartbeat component y 54 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 863 -->
    <ScalarVariable name="estimateY55" valueReference="862" causality="output" variability="continuous" initial="calculated" description="y_est[k+55] (4.3): predicted heartbeat component y 55 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 864 -->
    <ScalarVariable name="estimateY56" valueReference="863" causality="output" variability="continuous" initial="calculated" description="y_est[k+56] (4.3): predicted heartbeat component y 56 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 865 -->
    <ScalarVariable name="estimateY57" valueReference="864" causality="output" variability="continuous" initial="calculated" description="y_est[k+57] (4.3): predicted heartbeat component y 57 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 866 -->
    <ScalarVariable name="estimateY58" valueReference="865" causality="output" variability="continuous" initial="calculated" description="y_est[k+58] (4.3): predicted heartbeat component y 58 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 867 -->
    <ScalarVariable name="estimateY59" valueReference="866" causality="output" variability="continuous" initial="calculated" description="y_est[k+59] (4.3): predicted heartbeat component y 59 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 868 -->
    <ScalarVariable name="estimateY60" valueReference="867" causality="output" variability="continuous" initial="calculated" description="y_est[k+60] (4.3): predicted heartbeat component y 60 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 869 -->
    <ScalarVariable name="estimateY61" valueReference="868" causality="output" variability="continuous" initial="calculated" description="y_est[k+61] (4.3): predicted heartbeat component y 61 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 870 -->
    <ScalarVariable name="estimateY62" valueReference="869" causality="output" variability="continuous" initial="calculated" description="y_est[k+62] (4.3): predicted heartbeat component y 62 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 871 -->
    <ScalarVariable name="estimateY63" valueReference="870" causality="output" variability="continuous" initial="calculated" description="y_est[k+63] (4.3): predicted heartbeat component y 63 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 872 -->
    <ScalarVariable name="estimateY64" valueReference="871" causality="output" variability="continuous" initial="calculated" description="y_est[k+64] (4.3): predicted heartbeat component y 64 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 873 -->
    <ScalarVariable name="estimateY65" valueReference="872" causality="output" variability="continuous" initial="calculated" description="y_est[k+65] (4.3): predicted heartbeat component y 65 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 874 -->
    <ScalarVariable name="estimateY66" valueReference="873" causality="output" variability="continuous" initial="calculated" description="y_est[k+66] (4.3): predicted heartbeat component y 66 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 875 -->
    <ScalarVariable name="estimateY67" valueReference="874" causality="output" variability="continuous" initial="calculated" description="y_est[k+67] (4.3): predicted heartbeat component y 67 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 876 -->
    <ScalarVariable name="estimateY68" valueReference="875" causality="output" variability="continuous" initial="calculated" description="y_est[k+68] (4.3): predicted heartbeat component y 68 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 877 -->
    <ScalarVariable name="estimateY69" valueReference="876" causality="output" variability="continuous" initial="calculated" description="y_est[k+69] (4.3): predicted heartbeat component y 69 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 878 -->
    <ScalarVariable name="estimateY70" valueReference="877" causality="output" variability="continuous" initial="calculated" description="y_est[k+70] (4.3): predicted heartbeat component y 70 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 879 -->
    <ScalarVariable name="estimateY71" valueReference="878" causality="output" variability="continuous" initial="calculated" description="y_est[k+71] (4.3): predicted heartbeat component y 71 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 880 -->
    <ScalarVariable name="estimateY72" valueReference="879" causality="output" variability="continuous" initial="calculated" description="y_est[k+72] (4.3): predicted heartbeat component y 72 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 881 -->
    <ScalarVariable name="estimateY73" valueReference="880" causality="output" variability="continuous" initial="calculated" description="y_est[k+73] (4.3): predicted heartbeat component y 73 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 882 -->
    <ScalarVariable name="estimateY74" valueReference="881" causality="output" variability="continuous" initial="calculated" description="y_est[k+74] (4.3): predicted heartbeat component y 74 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 883 -->
    <ScalarVariable name="estimateY75" valueReference="882" causality="output" variability="continuous" initial="calculated" description="y_est[k+75] (4.3): predicted heartbeat component y 75 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 884 -->
    <ScalarVariable name="estimateY76" valueReference="883" causality="output" variability="continuous" initial="calculated" description="y_est[k+76] (4.3): predicted heartbeat component y 76 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 885 -->
    <ScalarVariable name="estimateY77" valueReference="884" causality="output" variability="continuous" initial="calculated" description="y_est[k+77] (4.3): predicted heartbeat component y 77 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 886 -->
    <ScalarVariable name="estimateY78" valueReference="885" causality="output" variability="continuous" initial="calculated" description="y_est[k+78] (4.3): predicted heartbeat component y 78 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 887 -->
    <ScalarVariable name="estimateY79" valueReference="886" causality="output" variability="continuous" initial="calculated" description="y_est[k+79] (4.3): predicted heartbeat component y 79 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 888 -->
    <ScalarVariable name="estimateY80" valueReference="887" causality="output" variability="continuous" initial="calculated" description="y_est[k+80] (4.3): predicted heartbeat component y 80 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 889 -->
    <ScalarVariable name="estimateY81" valueReference="888" causality="output" variability="continuous" initial="calculated" description="y_est[k+81] (4.3): predicted heartbeat component y 81 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 890 -->
    <ScalarVariable name="estimateY82" valueReference="889" causality="output" variability="continuous" initial="calculated" description="y_est[k+82] (4.3): predicted heartbeat component y 82 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 891 -->
    <ScalarVariable name="estimateY83" valueReference="890" causality="output" variability="continuous" initial="calculated" description="y_est[k+83] (4.3): predicted heartbeat component y 83 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 892 -->
    <ScalarVariable name="estimateY84" valueReference="891" causality="output" variability="continuous" initial="calculated" description="y_est[k+84] (4.3): predicted heartbeat component y 84 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 893 -->
    <ScalarVariable name="estimateY85" valueReference="892" causality="output" variability="continuous" initial="calculated" description="y_est[k+85] (4.3): predicted heartbeat component y 85 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 894 -->
    <ScalarVariable name="estimateY86" valueReference="893" causality="output" variability="continuous" initial="calculated" description="y_est[k+86] (4.3): predicted heartbeat component y 86 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 895 -->
    <ScalarVariable name="estimateY87" valueReference="894" causality="output" variability="continuous" initial="calculated" description="y_est[k+87] (4.3): predicted heartbeat component y 87 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 896 -->
    <ScalarVariable name="estimateY88" valueReference="895" causality="output" variability="continuous" initial="calculated" description="y_est[k+88] (4.3): predicted heartbeat component y 88 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 897 -->
    <ScalarVariable name="estimateY89" valueReference="896" causality="output" variability="continuous" initial="calculated" description="y_est[k+89] (4.3): predicted heartbeat component y 89 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 898 -->
    <ScalarVariable name="estimateY90" valueReference="897" causality="output" variability="continuous" initial="calculated" description="y_est[k+90] (4.3): predicted heartbeat component y 90 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 899 -->
    <ScalarVariable name="estimateY91" valueReference="898" causality="output" variability="continuous" initial="calculated" description="y_est[k+91] (4.3): predicted heartbeat component y 91 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 900 -->
    <ScalarVariable name="estimateY92" valueReference="899" causality="output" variability="continuous" initial="calculated" description="y_est[k+92] (4.3): predicted heartbeat component y 92 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 901 -->
    <ScalarVariable name="estimateY93" valueReference="900" causality="output" variability="continuous" initial="calculated" description="y_est[k+93] (4.3): predicted heartbeat component y 93 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 902 -->
    <ScalarVariable name="estimateY94" valueReference="901" causality="output" variability="continuous" initial="calculated" description="y_est[k+94] (4.3): predicted heartbeat component y 94 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 903 -->
    <ScalarVariable name="estimateY95" valueReference="902" causality="output" variability="continuous" initial="calculated" description="y_est[k+95] (4.3): predicted heartbeat component y 95 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 904 -->
    <ScalarVariable name="estimateY96" valueReference="903" causality="output" variability="continuous" initial="calculated" description="y_est[k+96] (4.3): predicted heartbeat component y 96 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 905 -->
    <ScalarVariable name="estimateY97" valueReference="904" causality="output" variability="continuous" initial="calculated" description="y_est[k+97] (4.3): predicted heartbeat component y 97 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 906 -->
    <ScalarVariable name="estimateY98" valueReference="905" causality="output" variability="continuous" initial="calculated" description="y_est[k+98] (4.3): predicted heartbeat component y 98 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 907 -->
    <ScalarVariable name="estimateY99" valueReference="906" causality="output" variability="continuous" initial="calculated" description="y_est[k+99] (4.3): predicted heartbeat component y 99 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 908 -->
    <ScalarVariable name="estimateY100" valueReference="907" causality="output" variability="continuous" initial="calculated" description="y_est[k+100] (4.3): predicted heartbeat component y 100 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 909 -->
    <ScalarVariable name="estimateY101" valueReference="908" causality="output" variability="continuous" initial="calculated" description="y_est[k+101] (4.3): predicted heartbeat component y 101 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 910 -->
    <ScalarVariable name="estimateY102" valueReference="909" causality="output" variability="continuous" initial="calculated" description="y_est[k+102] (4.3): predicted heartbeat component y 102 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 911 -->
    <ScalarVariable name="estimateY103" valueReference="910" causality="output" variability="continuous" initial="calculated" description="y_est[k+103] (4.3): predicted heartbeat component y 103 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 912 -->
    <ScalarVariable name="estimateY104" valueReference="911" causality="output" variability="continuous" initial="calculated" description="y_est[k+104] (4.3): predicted heartbeat component y 104 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 913 -->
    <ScalarVariable name="estimateY105" valueReference="912" causality="output" variability="continuous" initial="calculated" description="y_est[k+105] (4.3): predicted heartbeat component y 105 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 914 -->
    <ScalarVariable name="estimateY106" valueReference="913" causality="output" variability="continuous" initial="calculated" description="y_est[k+106] (4.3): predicted heartbeat component y 106 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 915 -->
    <ScalarVariable name="estimateY107" valueReference="914" causality="output" variability="continuous" initial="calculated" description="y_est[k+107] (4.3): predicted heartbeat component y 107 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 916 -->
    <ScalarVariable name="estimateY108" valueReference="915" causality="output" variability="continuous" initial="calculated" description="y_est[k+108] (4.3): predicted heartbeat component y 108 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 917 -->
    <ScalarVariable name="estimateY109" valueReference="916" causality="output" variability="continuous" initial="calculated" description="y_est[k+109] (4.3): predicted heartbeat component y 109 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 918 -->
    <ScalarVariable name="estimateY110" valueReference="917" causality="output" variability="continuous" initial="calculated" description="y_est[k+110] (4.3): predicted heartbeat component y 110 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 919 -->
    <ScalarVariable name="estimateY111" valueReference="918" causality="output" variability="continuous" initial="calculated" description="y_est[k+111] (4.3): predicted heartbeat component y 111 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 920 -->
    <ScalarVariable name="estimateY112" valueReference="919" causality="output" variability="continuous" initial="calculated" description="y_est[k+112] (4.3): predicted heartbeat component y 112 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 921 -->
    <ScalarVariable name="estimateY113" valueReference="920" causality="output" variability="continuous" initial="calculated" description="y_est[k+113] (4.3): predicted heartbeat component y 113 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 922 -->
    <ScalarVariable name="estimateY114" valueReference="921" causality="output" variability="continuous" initial="calculated" description="y_est[k+114] (4.3): predicted heartbeat component y 114 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 923 -->
    <ScalarVariable name="estimateY115" valueReference="922" causality="output" variability="continuous" initial="calculated" description="y_est[k+115] (4.3): predicted heartbeat component y 115 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 924 -->
    <ScalarVariable name="estimateY116" valueReference="923" causality="output" variability="continuous" initial="calculated" description="y_est[k+116] (4.3): predicted heartbeat component y 116 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 925 -->
    <ScalarVariable name="estimateY117" valueReference="924" causality="output" variability="continuous" initial="calculated" description="y_est[k+117] (4.3): predicted heartbeat component y 117 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 926 -->
    <ScalarVariable name="estimateY118" valueReference="925" causality="output" variability="continuous" initial="calculated" description="y_est[k+118] (4.3): predicted heartbeat component y 118 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 927 -->
    <ScalarVariable name="estimateY119" valueReference="926" causality="output" variability="continuous" initial="calculated" description="y_est[k+119] (4.3): predicted heartbeat component y 119 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 928 -->
    <ScalarVariable name="estimateY120" valueReference="927" causality="output" variability="continuous" initial="calculated" description="y_est[k+120] (4.3): predicted heartbeat component y 120 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 929 -->
    <ScalarVariable name="estimateY121" valueReference="928" causality="output" variability="continuous" initial="calculated" description="y_est[k+121] (4.3): predicted heartbeat component y 121 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 930 -->
    <ScalarVariable name="estimateY122" valueReference="929" causality="output" variability="continuous" initial="calculated" description="y_est[k+122] (4.3): predicted heartbeat component y 122 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 931 -->
    <ScalarVariable name="estimateY123" valueReference="930" causality="output" variability="continuous" initial="calculated" description="y_est[k+123] (4.3): predicted heartbeat component y 123 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 932 -->
    <ScalarVariable name="estimateY124" valueReference="931" causality="output" variability="continuous" initial="calculated" description="y_est[k+124] (4.3): predicted heartbeat component y 124 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 933 -->
    <ScalarVariable name="estimateY125" valueReference="932" causality="output" variability="continuous" initial="calculated" description="y_est[k+125] (4.3): predicted heartbeat component y 125 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 934 -->
    <ScalarVariable name="estimateY126" valueReference="933" causality="output" variability="continuous" initial="calculated" description="y_est[k+126] (4.3): predicted heartbeat component y 126 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 935 -->
    <ScalarVariable name="estimateY127" valueReference="934" causality="output" variability="continuous" initial="calculated" description="y_est[k+127] (4.3): predicted heartbeat component y 127 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 936 -->
    <ScalarVariable name="estimateY128" valueReference="935" causality="output" variability="continuous" initial="calculated" description="y_est[k+128] (4.3): predicted heartbeat component y 128 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 937 -->
    <ScalarVariable name="estimateY129" valueReference="936" causality="output" variability="continuous" initial="calculated" description="y_est[k+129] (4.3): predicted heartbeat component y 129 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 938 -->
    <ScalarVariable name="estimateY130" valueReference="937" causality="output" variability="continuous" initial="calculated" description="y_est[k+130] (4.3): predicted heartbeat component y 130 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 939 -->
    <ScalarVariable name="estimateY131" valueReference="938" causality="output" variability="continuous" initial="calculated" description="y_est[k+131] (4.3): predicted heartbeat component y 131 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 940 -->
    <ScalarVariable name="estimateY132" valueReference="939" causality="output" variability="continuous" initial="calculated" description="y_est[k+132] (4.3): predicted heartbeat component y 132 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 941 -->
    <ScalarVariable name="estimateY133" valueReference="940" causality="output" variability="continuous" initial="calculated" description="y_est[k+133] (4.3): predicted heartbeat component y 133 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 942 -->
    <ScalarVariable name="estimateY134" valueReference="941" causality="output" variability="continuous" initial="calculated" description="y_est[k+134] (4.3): predicted heartbeat component y 134 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 943 -->
    <ScalarVariable name="estimateY135" valueReference="942" causality="output" variability="continuous" initial="calculated" description="y_est[k+135] (4.3): predicted heartbeat component y 135 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 944 -->
    <ScalarVariable name="estimateY136" valueReference="943" causality="output" variability="continuous" initial="calculated" description="y_est[k+136] (4.3): predicted heartbeat component y 136 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 945 -->
    <ScalarVariable name="estimateY137" valueReference="944" causality="output" variability="continuous" initial="calculated" description="y_est[k+137] (4.3): predicted heartbeat component y 137 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 946 -->
    <ScalarVariable name="estimateY138" valueReference="945" causality="output" variability="continuous" initial="calculated" description="y_est[k+138] (4.3): predicted heartbeat component y 138 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 947 -->
    <ScalarVariable name="estimateY139" valueReference="946" causality="output" variability="continuous" initial="calculated" description="y_est[k+139] (4.3): predicted heartbeat component y 139 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 948 -->
    <ScalarVariable name="estimateY140" valueReference="947" causality="output" variability="continuous" initial="calculated" description="y_est[k+140] (4.3): predicted heartbeat component y 140 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 949 -->
    <ScalarVariable name="estimateY141" valueReference="948" causality="output" variability="continuous" initial="calculated" description="y_est[k+141] (4.3): predicted heartbeat component y 141 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 950 -->
    <ScalarVariable name="estimateY142" valueReference="949" causality="output" variability="continuous" initial="calculated" description="y_est[k+142] (4.3): predicted heartbeat component y 142 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 951 -->
    <ScalarVariable name="estimateY143" valueReference="950" causality="output" variability="continuous" initial="calculated" description="y_est[k+143] (4.3): predicted heartbeat component y 143 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 952 -->
    <ScalarVariable name="estimateY144" valueReference="951" causality="output" variability="continuous" initial="calculated" description="y_est[k+144] (4.3): predicted heartbeat component y 144 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 953 -->
    <ScalarVariable name="estimateY145" valueReference="952" causality="output" variability="continuous" initial="calculated" description="y_est[k+145] (4.3): predicted heartbeat component y 145 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 954 -->
    <ScalarVariable name="estimateY146" valueReference="953" causality="output" variability="continuous" initial="calculated" description="y_est[k+146] (4.3): predicted heartbeat component y 146 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 955 -->
    <ScalarVariable name="estimateY147" valueReference="954" causality="output" variability="continuous" initial="calculated" description="y_est[k+147] (4.3): predicted heartbeat component y 147 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 956 -->
    <ScalarVariable name="estimateY148" valueReference="955" causality="output" variability="continuous" initial="calculated" description="y_est[k+148] (4.3): predicted heartbeat component y 148 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 957 -->
    <ScalarVariable name="estimateY149" valueReference="956" causality="output" variability="continuous" initial="calculated" description="y_est[k+149] (4.3): predicted heartbeat component y 149 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 958 -->
    <ScalarVariable name="estimateY150" valueReference="957" causality="output" variability="continuous" initial="calculated" description="y_est[k+150] (4.3): predicted heartbeat component y 150 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 959 -->
    <ScalarVariable name="estimateY151" valueReference="958" causality="output" variability="continuous" initial="calculated" description="y_est[k+151] (4.3): predicted heartbeat component y 151 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 960 -->
    <ScalarVariable name="estimateY152" valueReference="959" causality="output" variability="continuous" initial="calculated" description="y_est[k+152] (4.3): predicted heartbeat component y 152 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 961 -->
    <ScalarVariable name="estimateY153" valueReference="960" causality="output" variability="continuous" initial="calculated" description="y_est[k+153] (4.3): predicted heartbeat component y 153 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 962 -->
    <ScalarVariable name="estimateY154" valueReference="961" causality="output" variability="continuous" initial="calculated" description="y_est[k+154] (4.3): predicted heartbeat component y 154 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 963 -->
    <ScalarVariable name="estimateY155" valueReference="962" causality="output" variability="continuous" initial="calculated" description="y_est[k+155] (4.3): predicted heartbeat component y 155 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 964 -->
    <ScalarVariable name="estimateY156" valueReference="963" causality="output" variability="continuous" initial="calculated" description="y_est[k+156] (4.3): predicted heartbeat component y 156 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 965 -->
    <ScalarVariable name="estimateY157" valueReference="964" causality="output" variability="continuous" initial="calculated" description="y_est[k+157] (4.3): predicted heartbeat component y 157 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 966 -->
    <ScalarVariable name="estimateY158" valueReference="965" causality="output" variability="continuous" initial="calculated" description="y_est[k+158] (4.3): predicted heartbeat component y 158 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 967 -->
    <ScalarVariable name="estimateY159" valueReference="966" causality="output" variability="continuous" initial="calculated" description="y_est[k+159] (4.3): predicted heartbeat component y 159 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 968 -->
    <ScalarVariable name="estimateY160" valueReference="967" causality="output" variability="continuous" initial="calculated" description="y_est[k+160] (4.3): predicted heartbeat component y 160 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 969 -->
    <ScalarVariable name="estimateY161" valueReference="968" causality="output" variability="continuous" initial="calculated" description="y_est[k+161] (4.3): predicted heartbeat component y 161 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 970 -->
    <ScalarVariable name="estimateY162" valueReference="969" causality="output" variability="continuous" initial="calculated" description="y_est[k+162] (4.3): predicted heartbeat component y 162 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 971 -->
    <ScalarVariable name="estimateY163" valueReference="970" causality="output" variability="continuous" initial="calculated" description="y_est[k+163] (4.3): predicted heartbeat component y 163 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 972 -->
    <ScalarVariable name="estimateY164" valueReference="971" causality="output" variability="continuous" initial="calculated" description="y_est[k+164] (4.3): predicted heartbeat component y 164 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 973 -->
    <ScalarVariable name="estimateY165" valueReference="972" causality="output" variability="continuous" initial="calculated" description="y_est[k+165] (4.3): predicted heartbeat component y 165 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 974 -->
    <ScalarVariable name="estimateY166" valueReference="973" causality="output" variability="continuous" initial="calculated" description="y_est[k+166] (4.3): predicted heartbeat component y 166 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 975 -->
    <ScalarVariable name="estimateY167" valueReference="974" causality="output" variability="continuous" initial="calculated" description="y_est[k+167] (4.3): predicted heartbeat component y 167 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 976 -->
    <ScalarVariable name="estimateY168" valueReference="975" causality="output" variability="continuous" initial="calculated" description="y_est[k+168] (4.3): predicted heartbeat component y 168 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 977 -->
    <ScalarVariable name="estimateY169" valueReference="976" causality="output" variability="continuous" initial="calculated" description="y_est[k+169] (4.3): predicted heartbeat component y 169 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 978 -->
    <ScalarVariable name="estimateY170" valueReference="977" causality="output" variability="continuous" initial="calculated" description="y_est[k+170] (4.3): predicted heartbeat component y 170 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 979 -->
    <ScalarVariable name="estimateY171" valueReference="978" causality="output" variability="continuous" initial="calculated" description="y_est[k+171] (4.3): predicted heartbeat component y 171 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 980 -->
    <ScalarVariable name="estimateY172" valueReference="979" causality="output" variability="continuous" initial="calculated" description="y_est[k+172] (4.3): predicted heartbeat component y 172 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 981 -->
    <ScalarVariable name="estimateY173" valueReference="980" causality="output" variability="continuous" initial="calculated" description="y_est[k+173] (4.3): predicted heartbeat component y 173 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 982 -->
    <ScalarVariable name="estimateY174" valueReference="981" causality="output" variability="continuous" initial="calculated" description="y_est[k+174] (4.3): predicted heartbeat component y 174 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 983 -->
    <ScalarVariable name="estimateY175" valueReference="982" causality="output" variability="continuous" initial="calculated" description="y_est[k+175] (4.3): predicted heartbeat component y 175 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 984 -->
    <ScalarVariable name="estimateY176" valueReference="983" causality="output" variability="continuous" initial="calculated" description="y_est[k+176] (4.3): predicted heartbeat component y 176 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 985 -->
    <ScalarVariable name="estimateY177" valueReference="984" causality="output" variability="continuous" initial="calculated" description="y_est[k+177] (4.3): predicted heartbeat component y 177 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 986 -->
    <ScalarVariable name="estimateY178" valueReference="985" causality="output" variability="continuous" initial="calculated" description="y_est[k+178] (4.3): predicted heartbeat component y 178 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 987 -->
    <ScalarVariable name="estimateY179" valueReference="986" causality="output" variability="continuous" initial="calculated" description="y_est[k+179] (4.3): predicted heartbeat component y 179 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 988 -->
    <ScalarVariable name="estimateY180" valueReference="987" causality="output" variability="continuous" initial="calculated" description="y_est[k+180] (4.3): predicted heartbeat component y 180 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 989 -->
    <ScalarVariable name="estimateY181" valueReference="988" causality="output" variability="continuous" initial="calculated" description="y_est[k+181] (4.3): predicted heartbeat component y 181 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 990 -->
    <ScalarVariable name="estimateY182" valueReference="989" causality="output" variability="continuous" initial="calculated" description="y_est[k+182] (4.3): predicted heartbeat component y 182 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 991 -->
    <ScalarVariable name="estimateY183" valueReference="990" causality="output" variability="continuous" initial="calculated" description="y_est[k+183] (4.3): predicted heartbeat component y 183 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 992 -->
    <ScalarVariable name="estimateY184" valueReference="991" causality="output" variability="continuous" initial="calculated" description="y_est[k+184] (4.3): predicted heartbeat component y 184 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 993 -->
    <ScalarVariable name="estimateY185" valueReference="992" causality="output" variability="continuous" initial="calculated" description="y_est[k+185] (4.3): predicted heartbeat component y 185 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 994 -->
    <ScalarVariable name="estimateY186" valueReference="993" causality="output" variability="continuous" initial="calculated" description="y_est[k+186] (4.3): predicted heartbeat component y 186 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 995 -->
    <ScalarVariable name="estimateY187" valueReference="994" causality="output" variability="continuous" initial="calculated" description="y_est[k+187] (4.3): predicted heartbeat component y 187 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 996 -->
    <ScalarVariable name="estimateY188" valueReference="995" causality="output" variability="continuous" initial="calculated" description="y_est[k+188] (4.3): predicted heartbeat component y 188 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 997 -->
    <ScalarVariable name="estimateY189" valueReference="996" causality="output" variability="continuous" initial="calculated" description="y_est[k+189] (4.3): predicted heartbeat component y 189 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 998 -->
    <ScalarVariable name="estimateY190" valueReference="997" causality="output" variability="continuous" initial="calculated" description="y_est[k+190] (4.3): predicted heartbeat component y 190 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 999 -->
    <ScalarVariable name="estimateY191" valueReference="998" causality="output" variability="continuous" initial="calculated" description="y_est[k+191] (4.3): predicted heartbeat component y 191 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1000 -->
    <ScalarVariable name="estimateY192" valueReference="999" causality="output" variability="continuous" initial="calculated" description="y_est[k+192] (4.3): predicted heartbeat component y 192 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1001 -->
    <ScalarVariable name="estimateY193" valueReference="1000" causality="output" variability="continuous" initial="calculated" description="y_est[k+193] (4.3): predicted heartbeat component y 193 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1002 -->
    <ScalarVariable name="estimateY194" valueReference="1001" causality="output" variability="continuous" initial="calculated" description="y_est[k+194] (4.3): predicted heartbeat component y 194 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1003 -->
    <ScalarVariable name="estimateY195" valueReference="1002" causality="output" variability="continuous" initial="calculated" description="y_est[k+195] (4.3): predicted heartbeat component y 195 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1004 -->
    <ScalarVariable name="estimateY196" valueReference="1003" causality="output" variability="continuous" initial="calculated" description="y_est[k+196] (4.3): predicted heartbeat component y 196 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1005 -->
    <ScalarVariable name="estimateY197" valueReference="1004" causality="output" variability="continuous" initial="calculated" description="y_est[k+197] (4.3): predicted heartbeat component y 197 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1006 -->
    <ScalarVariable name="estimateY198" valueReference="1005" causality="output" variability="continuous" initial="calculated" description="y_est[k+198] (4.3): predicted heartbeat component y 198 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1007 -->
    <ScalarVariable name="estimateY199" valueReference="1006" causality="output" variability="continuous" initial="calculated" description="y_est[k+199] (4.3): predicted heartbeat component y 199 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1008 -->
    <ScalarVariable name="estimateY200" valueReference="1007" causality="output" variability="continuous" initial="calculated" description="y_est[k+200] (4.3): predicted heartbeat component y 200 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1009 -->
    <ScalarVariable name="estimateZ0" valueReference="1008" causality="output" variability="continuous" initial="calculated" description="y_est[k+0] (4.3): predicted heartbeat component z 0 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1010 -->
    <ScalarVariable name="estimateZ1" valueReference="1009" causality="output" variability="continuous" initial="calculated" description="y_est[k+1] (4.3): predicted heartbeat component z 1 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1011 -->
    <ScalarVariable name="estimateZ2" valueReference="1010" causality="output" variability="continuous" initial="calculated" description="y_est[k+2] (4.3): predicted heartbeat component z 2 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1012 -->
    <ScalarVariable name="estimateZ3" valueReference="1011" causality="output" variability="continuous" initial="calculated" description="y_est[k+3] (4.3): predicted heartbeat component z 3 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1013 -->
    <ScalarVariable name="estimateZ4" valueReference="1012" causality="output" variability="continuous" initial="calculated" description="y_est[k+4] (4.3): predicted heartbeat component z 4 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1014 -->
    <ScalarVariable name="estimateZ5" valueReference="1013" causality="output" variability="continuous" initial="calculated" description="y_est[k+5] (4.3): predicted heartbeat component z 5 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1015 -->
    <ScalarVariable name="estimateZ6" valueReference="1014" causality="output" variability="continuous" initial="calculated" description="y_est[k+6] (4.3): predicted heartbeat component z 6 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1016 -->
    <ScalarVariable name="estimateZ7" valueReference="1015" causality="output" variability="continuous" initial="calculated" description="y_est[k+7] (4.3): predicted heartbeat component z 7 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1017 -->
    <ScalarVariable name="estimateZ8" valueReference="1016" causality="output" variability="continuous" initial="calculated" description="y_est[k+8] (4.3): predicted heartbeat component z 8 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1018 -->
    <ScalarVariable name="estimateZ9" valueReference="1017" causality="output" variability="continuous" initial="calculated" description="y_est[k+9] (4.3): predicted heartbeat component z 9 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1019 -->
    <ScalarVariable name="estimateZ10" valueReference="1018" causality="output" variability="continuous" initial="calculated" description="y_est[k+10] (4.3): predicted heartbeat component z 10 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1020 -->
    <ScalarVariable name="estimateZ11" valueReference="1019" causality="output" variability="continuous" initial="calculated" description="y_est[k+11] (4.3): predicted heartbeat component z 11 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1021 -->
    <ScalarVariable name="estimateZ12" valueReference="1020" causality="output" variability="continuous" initial="calculated" description="y_est[k+12] (4.3): predicted heartbeat component z 12 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1022 -->
    <ScalarVariable name="estimateZ13" valueReference="1021" causality="output" variability="continuous" initial="calculated" description="y_est[k+13] (4.3): predicted heartbeat component z 13 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1023 -->
    <ScalarVariable name="estimateZ14" valueReference="1022" causality="output" variability="continuous" initial="calculated" description="y_est[k+14] (4.3): predicted heartbeat component z 14 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1024 -->
    <ScalarVariable name="estimateZ15" valueReference="1023" causality="output" variability="continuous" initial="calculated" description="y_est[k+15] (4.3): predicted heartbeat component z 15 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1025 -->
    <ScalarVariable name="estimateZ16" valueReference="1024" causality="output" variability="continuous" initial="calculated" description="y_est[k+16] (4.3): predicted heartbeat component z 16 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1026 -->
    <ScalarVariable name="estimateZ17" valueReference="1025" causality="output" variability="continuous" initial="calculated" description="y_est[k+17] (4.3): predicted heartbeat component z 17 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1027 -->
    <ScalarVariable name="estimateZ18" valueReference="1026" causality="output" variability="continuous" initial="calculated" description="y_est[k+18] (4.3): predicted heartbeat component z 18 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1028 -->
    <ScalarVariable name="estimateZ19" valueReference="1027" causality="output" variability="continuous" initial="calculated" description="y_est[k+19] (4.3): predicted heartbeat component z 19 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1029 -->
    <ScalarVariable name="estimateZ20" valueReference="1028" causality="output" variability="continuous" initial="calculated" description="y_est[k+20] (4.3): predicted heartbeat component z 20 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1030 -->
    <ScalarVariable name="estimateZ21" valueReference="1029" causality="output" variability="continuous" initial="calculated" description="y_est[k+21] (4.3): predicted heartbeat component z 21 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1031 -->
    <ScalarVariable name="estimateZ22" valueReference="1030" causality="output" variability="continuous" initial="calculated" description="y_est[k+22] (4.3): predicted heartbeat component z 22 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1032 -->
    <ScalarVariable name="estimateZ23" valueReference="1031" causality="output" variability="continuous" initial="calculated" description="y_est[k+23] (4.3): predicted heartbeat component z 23 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1033 -->
    <ScalarVariable name="estimateZ24" valueReference="1032" causality="output" variability="continuous" initial="calculated" description="y_est[k+24] (4.3): predicted heartbeat component z 24 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1034 -->
    <ScalarVariable name="estimateZ25" valueReference="1033" causality="output" variability="continuous" initial="calculated" description="y_est[k+25] (4.3): predicted heartbeat component z 25 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1035 -->
    <ScalarVariable name="estimateZ26" valueReference="1034" causality="output" variability="continuous" initial="calculated" description="y_est[k+26] (4.3): predicted heartbeat component z 26 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1036 -->
    <ScalarVariable name="estimateZ27" valueReference="1035" causality="output" variability="continuous" initial="calculated" description="y_est[k+27] (4.3): predicted heartbeat component z 27 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1037 -->
    <ScalarVariable name="estimateZ28" valueReference="1036" causality="output" variability="continuous" initial="calculated" description="y_est[k+28] (4.3): predicted heartbeat component z 28 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1038 -->
    <ScalarVariable name="estimateZ29" valueReference="1037" causality="output" variability="continuous" initial="calculated" description="y_est[k+29] (4.3): predicted heartbeat component z 29 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1039 -->
    <ScalarVariable name="estimateZ30" valueReference="1038" causality="output" variability="continuous" initial="calculated" description="y_est[k+30] (4.3): predicted heartbeat component z 30 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1040 -->
    <ScalarVariable name="estimateZ31" valueReference="1039" causality="output" variability="continuous" initial="calculated" description="y_est[k+31] (4.3): predicted heartbeat component z 31 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1041 -->
    <ScalarVariable name="estimateZ32" valueReference="1040" causality="output" variability="continuous" initial="calculated" description="y_est[k+32] (4.3): predicted heartbeat component z 32 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1042 -->
    <ScalarVariable name="estimateZ33" valueReference="1041" causality="output" variability="continuous" initial="calculated" description="y_est[k+33] (4.3): predicted heartbeat component z 33 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1043 -->
    <ScalarVariable name="estimateZ34" valueReference="1042" causality="output" variability="continuous" initial="calculated" description="y_est[k+34] (4.3): predicted heartbeat component z 34 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1044 -->
    <ScalarVariable name="estimateZ35" valueReference="1043" causality="output" variability="continuous" initial="calculated" description="y_est[k+35] (4.3): predicted heartbeat component z 35 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1045 -->
    <ScalarVariable name="estimateZ36" valueReference="1044" causality="output" variability="continuous" initial="calculated" description="y_est[k+36] (4.3): predicted heartbeat component z 36 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1046 -->
    <ScalarVariable name="estimateZ37" valueReference="1045" causality="output" variability="continuous" initial="calculated" description="y_est[k+37] (4.3): predicted heartbeat component z 37 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1047 -->
    <ScalarVariable name="estimateZ38" valueReference="1046" causality="output" variability="continuous" initial="calculated" description="y_est[k+38] (4.3): predicted heartbeat component z 38 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1048 -->
    <ScalarVariable name="estimateZ39" valueReference="1047" causality="output" variability="continuous" initial="calculated" description="y_est[k+39] (4.3): predicted heartbeat component z 39 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1049 -->
    <ScalarVariable name="estimateZ40" valueReference="1048" causality="output" variability="continuous" initial="calculated" description="y_est[k+40] (4.3): predicted heartbeat component z 40 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1050 -->
    <ScalarVariable name="estimateZ41" valueReference="1049" causality="output" variability="continuous" initial="calculated" description="y_est[k+41] (4.3): predicted heartbeat component z 41 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1051 -->
    <ScalarVariable name="estimateZ42" valueReference="1050" causality="output" variability="continuous" initial="calculated" description="y_est[k+42] (4.3): predicted heartbeat component z 42 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1052 -->
    <ScalarVariable name="estimateZ43" valueReference="1051" causality="output" variability="continuous" initial="calculated" description="y_est[k+43] (4.3): predicted heartbeat component z 43 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1053 -->
    <ScalarVariable name="estimateZ44" valueReference="1052" causality="output" variability="continuous" initial="calculated" description="y_est[k+44] (4.3): predicted heartbeat component z 44 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1054 -->
    <ScalarVariable name="estimateZ45" valueReference="1053" causality="output" variability="continuous" initial="calculated" description="y_est[k+45] (4.3): predicted heartbeat component z 45 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1055 -->
    <ScalarVariable name="estimateZ46" valueReference="1054" causality="output" variability="continuous" initial="calculated" description="y_est[k+46] (4.3): predicted heartbeat component z 46 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1056 -->
    <ScalarVariable name="estimateZ47" valueReference="1055" causality="output" variability="continuous" initial="calculated" description="y_est[k+47] (4.3): predicted heartbeat component z 47 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1057 -->
    <ScalarVariable name="estimateZ48" valueReference="1056" causality="output" variability="continuous" initial="calculated" description="y_est[k+48] (4.3): predicted heartbeat component z 48 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1058 -->
    <ScalarVariable name="estimateZ49" valueReference="1057" causality="output" variability="continuous" initial="calculated" description="y_est[k+49] (4.3): predicted heartbeat component z 49 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1059 -->
    <ScalarVariable name="estimateZ50" valueReference="1058" causality="output" variability="continuous" initial="calculated" description="y_est[k+50] (4.3): predicted heartbeat component z 50 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1060 -->
    <ScalarVariable name="estimateZ51" valueReference="1059" causality="output" variability="continuous" initial="calculated" description="y_est[k+51] (4.3): predicted heartbeat component z 51 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1061 -->
    <ScalarVariable name="estimateZ52" valueReference="1060" causality="output" variability="continuous" initial="calculated" description="y_est[k+52] (4.3): predicted heartbeat component z 52 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1062 -->
    <ScalarVariable name="estimateZ53" valueReference="1061" causality="output" variability="continuous" initial="calculated" description="y_est[k+53] (4.3): predicted heartbeat component z 53 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1063 -->
    <ScalarVariable name="estimateZ54" valueReference="1062" causality="output" variability="continuous" initial="calculated" description="y_est[k+54] (4.3): predicted heartbeat component z 54 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1064 -->
    <ScalarVariable name="estimateZ55" valueReference="1063" causality="output" variability="continuous" initial="calculated" description="y_est[k+55] (4.3): predicted heartbeat component z 55 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1065 -->
    <ScalarVariable name="estimateZ56" valueReference="1064" causality="output" variability="continuous" initial="calculated" description="y_est[k+56] (4.3): predicted heartbeat component z 56 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1066 -->
    <ScalarVariable name="estimateZ57" valueReference="1065" causality="output" variability="continuous" initial="calculated" description="y_est[k+57] (4.3): predicted heartbeat component z 57 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1067 -->
    <ScalarVariable name="estimateZ58" valueReference="1066" causality="output" variability="continuous" initial="calculated" description="y_est[k+58] (4.3): predicted heartbeat component z 58 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1068 -->
    <ScalarVariable name="estimateZ59" valueReference="1067" causality="output" variability="continuous" initial="calculated" description="y_est[k+59] (4.3): predicted heartbeat component z 59 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1069 -->
    <ScalarVariable name="estimateZ60" valueReference="1068" causality="output" variability="continuous" initial="calculated" description="y_est[k+60] (4.3): predicted heartbeat component z 60 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1070 -->
    <ScalarVariable name="estimateZ61" valueReference="1069" causality="output" variability="continuous" initial="calculated" description="y_est[k+61] (4.3): predicted heartbeat component z 61 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1071 -->
    <ScalarVariable name="estimateZ62" valueReference="1070" causality="output" variability="continuous" initial="calculated" description="y_est[k+62] (4.3): predicted heartbeat component z 62 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1072 -->
    <ScalarVariable name="estimateZ63" valueReference="1071" causality="output" variability="continuous" initial="calculated" description="y_est[k+63] (4.3): predicted heartbeat component z 63 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1073 -->
    <ScalarVariable name="estimateZ64" valueReference="1072" causality="output" variability="continuous" initial="calculated" description="y_est[k+64] (4.3): predicted heartbeat component z 64 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1074 -->
    <ScalarVariable name="estimateZ65" valueReference="1073" causality="output" variability="continuous" initial="calculated" description="y_est[k+65] (4.3): predicted heartbeat component z 65 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1075 -->
    <ScalarVariable name="estimateZ66" valueReference="1074" causality="output" variability="continuous" initial="calculated" description="y_est[k+66] (4.3): predicted heartbeat component z 66 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1076 -->
    <ScalarVariable name="estimateZ67" valueReference="1075" causality="output" variability="continuous" initial="calculated" description="y_est[k+67] (4.3): predicted heartbeat component z 67 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1077 -->
    <ScalarVariable name="estimateZ68" valueReference="1076" causality="output" variability="continuous" initial="calculated" description="y_est[k+68] (4.3): predicted heartbeat component z 68 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1078 -->
    <ScalarVariable name="estimateZ69" valueReference="1077" causality="output" variability="continuous" initial="calculated" description="y_est[k+69] (4.3): predicted heartbeat component z 69 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1079 -->
    <ScalarVariable name="estimateZ70" valueReference="1078" causality="output" variability="continuous" initial="calculated" description="y_est[k+70] (4.3): predicted heartbeat component z 70 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1080 -->
    <ScalarVariable name="estimateZ71" valueReference="1079" causality="output" variability="continuous" initial="calculated" description="y_est[k+71] (4.3): predicted heartbeat component z 71 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1081 -->
    <ScalarVariable name="estimateZ72" valueReference="1080" causality="output" variability="continuous" initial="calculated" description="y_est[k+72] (4.3): predicted heartbeat component z 72 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1082 -->
    <ScalarVariable name="estimateZ73" valueReference="1081" causality="output" variability="continuous" initial="calculated" description="y_est[k+73] (4.3): predicted heartbeat component z 73 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1083 -->
    <ScalarVariable name="estimateZ74" valueReference="1082" causality="output" variability="continuous" initial="calculated" description="y_est[k+74] (4.3): predicted heartbeat component z 74 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1084 -->
    <ScalarVariable name="estimateZ75" valueReference="1083" causality="output" variability="continuous" initial="calculated" description="y_est[k+75] (4.3): predicted heartbeat component z 75 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1085 -->
    <ScalarVariable name="estimateZ76" valueReference="1084" causality="output" variability="continuous" initial="calculated" description="y_est[k+76] (4.3): predicted heartbeat component z 76 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1086 -->
    <ScalarVariable name="estimateZ77" valueReference="1085" causality="output" variability="continuous" initial="calculated" description="y_est[k+77] (4.3): predicted heartbeat component z 77 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1087 -->
    <ScalarVariable name="estimateZ78" valueReference="1086" causality="output" variability="continuous" initial="calculated" description="y_est[k+78] (4.3): predicted heartbeat component z 78 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1088 -->
    <ScalarVariable name="estimateZ79" valueReference="1087" causality="output" variability="continuous" initial="calculated" description="y_est[k+79] (4.3): predicted heartbeat component z 79 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1089 -->
    <ScalarVariable name="estimateZ80" valueReference="1088" causality="output" variability="continuous" initial="calculated" description="y_est[k+80] (4.3): predicted heartbeat component z 80 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1090 -->
    <ScalarVariable name="estimateZ81" valueReference="1089" causality="output" variability="continuous" initial="calculated" description="y_est[k+81] (4.3): predicted heartbeat component z 81 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1091 -->
    <ScalarVariable name="estimateZ82" valueReference="1090" causality="output" variability="continuous" initial="calculated" description="y_est[k+82] (4.3): predicted heartbeat component z 82 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1092 -->
    <ScalarVariable name="estimateZ83" valueReference="1091" causality="output" variability="continuous" initial="calculated" description="y_est[k+83] (4.3): predicted heartbeat component z 83 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1093 -->
    <ScalarVariable name="estimateZ84" valueReference="1092" causality="output" variability="continuous" initial="calculated" description="y_est[k+84] (4.3): predicted heartbeat component z 84 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1094 -->
    <ScalarVariable name="estimateZ85" valueReference="1093" causality="output" variability="continuous" initial="calculated" description="y_est[k+85] (4.3): predicted heartbeat component z 85 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1095 -->
    <ScalarVariable name="estimateZ86" valueReference="1094" causality="output" variability="continuous" initial="calculated" description="y_est[k+86] (4.3): predicted heartbeat component z 86 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1096 -->
    <ScalarVariable name="estimateZ87" valueReference="1095" causality="output" variability="continuous" initial="calculated" description="y_est[k+87] (4.3): predicted heartbeat component z 87 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1097 -->
    <ScalarVariable name="estimateZ88" valueReference="1096" causality="output" variability="continuous" initial="calculated" description="y_est[k+88] (4.3): predicted heartbeat component z 88 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1098 -->
    <ScalarVariable name="estimateZ89" valueReference="1097" causality="output" variability="continuous" initial="calculated" description="y_est[k+89] (4.3): predicted heartbeat component z 89 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1099 -->
    <ScalarVariable name="estimateZ90" valueReference="1098" causality="output" variability="continuous" initial="calculated" description="y_est[k+90] (4.3): predicted heartbeat component z 90 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1100 -->
    <ScalarVariable name="estimateZ91" valueReference="1099" causality="output" variability="continuous" initial="calculated" description="y_est[k+91] (4.3): predicted heartbeat component z 91 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1101 -->
    <ScalarVariable name="estimateZ92" valueReference="1100" causality="output" variability="continuous" initial="calculated" description="y_est[k+92] (4.3): predicted heartbeat component z 92 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1102 -->
    <ScalarVariable name="estimateZ93" valueReference="1101" causality="output" variability="continuous" initial="calculated" description="y_est[k+93] (4.3): predicted heartbeat component z 93 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1103 -->
    <ScalarVariable name="estimateZ94" valueReference="1102" causality="output" variability="continuous" initial="calculated" description="y_est[k+94] (4.3): predicted heartbeat component z 94 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1104 -->
    <ScalarVariable name="estimateZ95" valueReference="1103" causality="output" variability="continuous" initial="calculated" description="y_est[k+95] (4.3): predicted heartbeat component z 95 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1105 -->
    <ScalarVariable name="estimateZ96" valueReference="1104" causality="output" variability="continuous" initial="calculated" description="y_est[k+96] (4.3): predicted heartbeat component z 96 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1106 -->
    <ScalarVariable name="estimateZ97" valueReference="1105" causality="output" variability="continuous" initial="calculated" description="y_est[k+97] (4.3): predicted heartbeat component z 97 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1107 -->
    <ScalarVariable name="estimateZ98" valueReference="1106" causality="output" variability="continuous" initial="calculated" description="y_est[k+98] (4.3): predicted heartbeat component z 98 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1108 -->
    <ScalarVariable name="estimateZ99" valueReference="1107" causality="output" variability="continuous" initial="calculated" description="y_est[k+99] (4.3): predicted heartbeat component z 99 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1109 -->
    <ScalarVariable name="estimateZ100" valueReference="1108" causality="output" variability="continuous" initial="calculated" description="y_est[k+100] (4.3): predicted heartbeat component z 100 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1110 -->
    <ScalarVariable name="estimateZ101" valueReference="1109" causality="output" variability="continuous" initial="calculated" description="y_est[k+101] (4.3): predicted heartbeat component z 101 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1111 -->
    <ScalarVariable name="estimateZ102" valueReference="1110" causality="output" variability="continuous" initial="calculated" description="y_est[k+102] (4.3): predicted heartbeat component z 102 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1112 -->
    <ScalarVariable name="estimateZ103" valueReference="1111" causality="output" variability="continuous" initial="calculated" description="y_est[k+103] (4.3): predicted heartbeat component z 103 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1113 -->
    <ScalarVariable name="estimateZ104" valueReference="1112" causality="output" variability="continuous" initial="calculated" description="y_est[k+104] (4.3): predicted heartbeat component z 104 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1114 -->
    <ScalarVariable name="estimateZ105" valueReference="1113" causality="output" variability="continuous" initial="calculated" description="y_est[k+105] (4.3): predicted heartbeat component z 105 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1115 -->
    <ScalarVariable name="estimateZ106" valueReference="1114" causality="output" variability="continuous" initial="calculated" description="y_est[k+106] (4.3): predicted heartbeat component z 106 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1116 -->
    <ScalarVariable name="estimateZ107" valueReference="1115" causality="output" variability="continuous" initial="calculated" description="y_est[k+107] (4.3): predicted heartbeat component z 107 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1117 -->
    <ScalarVariable name="estimateZ108" valueReference="1116" causality="output" variability="continuous" initial="calculated" description="y_est[k+108] (4.3): predicted heartbeat component z 108 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1118 -->
    <ScalarVariable name="estimateZ109" valueReference="1117" causality="output" variability="continuous" initial="calculated" description="y_est[k+109] (4.3): predicted heartbeat component z 109 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1119 -->
    <ScalarVariable name="estimateZ110" valueReference="1118" causality="output" variability="continuous" initial="calculated" description="y_est[k+110] (4.3): predicted heartbeat component z 110 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1120 -->
    <ScalarVariable name="estimateZ111" valueReference="1119" causality="output" variability="continuous" initial="calculated" description="y_est[k+111] (4.3): predicted heartbeat component z 111 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1121 -->
    <ScalarVariable name="estimateZ112" valueReference="1120" causality="output" variability="continuous" initial="calculated" description="y_est[k+112] (4.3): predicted heartbeat component z 112 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1122 -->
    <ScalarVariable name="estimateZ113" valueReference="1121" causality="output" variability="continuous" initial="calculated" description="y_est[k+113] (4.3): predicted heartbeat component z 113 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1123 -->
    <ScalarVariable name="estimateZ114" valueReference="1122" causality="output" variability="continuous" initial="calculated" description="y_est[k+114] (4.3): predicted heartbeat component z 114 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1124 -->
    <ScalarVariable name="estimateZ115" valueReference="1123" causality="output" variability="continuous" initial="calculated" description="y_est[k+115] (4.3): predicted heartbeat component z 115 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1125 -->
    <ScalarVariable name="estimateZ116" valueReference="1124" causality="output" variability="continuous" initial="calculated" description="y_est[k+116] (4.3): predicted heartbeat component z 116 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1126 -->
    <ScalarVariable name="estimateZ117" valueReference="1125" causality="output" variability="continuous" initial="calculated" description="y_est[k+117] (4.3): predicted heartbeat component z 117 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1127 -->
    <ScalarVariable name="estimateZ118" valueReference="1126" causality="output" variability="continuous" initial="calculated" description="y_est[k+118] (4.3): predicted heartbeat component z 118 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1128 -->
    <ScalarVariable name="estimateZ119" valueReference="1127" causality="output" variability="continuous" initial="calculated" description="y_est[k+119] (4.3): predicted heartbeat component z 119 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1129 -->
    <ScalarVariable name="estimateZ120" valueReference="1128" causality="output" variability="continuous" initial="calculated" description="y_est[k+120] (4.3): predicted heartbeat component z 120 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1130 -->
    <ScalarVariable name="estimateZ121" valueReference="1129" causality="output" variability="continuous" initial="calculated" description="y_est[k+121] (4.3): predicted heartbeat component z 121 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1131 -->
    <ScalarVariable name="estimateZ122" valueReference="1130" causality="output" variability="continuous" initial="calculated" description="y_est[k+122] (4.3): predicted heartbeat component z 122 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1132 -->
    <ScalarVariable name="estimateZ123" valueReference="1131" causality="output" variability="continuous" initial="calculated" description="y_est[k+123] (4.3): predicted heartbeat component z 123 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1133 -->
    <ScalarVariable name="estimateZ124" valueReference="1132" causality="output" variability="continuous" initial="calculated" description="y_est[k+124] (4.3): predicted heartbeat component z 124 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1134 -->
    <ScalarVariable name="estimateZ125" valueReference="1133" causality="output" variability="continuous" initial="calculated" description="y_est[k+125] (4.3): predicted heartbeat component z 125 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1135 -->
    <ScalarVariable name="estimateZ126" valueReference="1134" causality="output" variability="continuous" initial="calculated" description="y_est[k+126] (4.3): predicted heartbeat component z 126 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1136 -->
    <ScalarVariable name="estimateZ127" valueReference="1135" causality="output" variability="continuous" initial="calculated" description="y_est[k+127] (4.3): predicted heartbeat component z 127 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1137 -->
    <ScalarVariable name="estimateZ128" valueReference="1136" causality="output" variability="continuous" initial="calculated" description="y_est[k+128] (4.3): predicted heartbeat component z 128 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1138 -->
    <ScalarVariable name="estimateZ129" valueReference="1137" causality="output" variability="continuous" initial="calculated" description="y_est[k+129] (4.3): predicted heartbeat component z 129 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1139 -->
    <ScalarVariable name="estimateZ130" valueReference="1138" causality="output" variability="continuous" initial="calculated" description="y_est[k+130] (4.3): predicted heartbeat component z 130 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1140 -->
    <ScalarVariable name="estimateZ131" valueReference="1139" causality="output" variability="continuous" initial="calculated" description="y_est[k+131] (4.3): predicted heartbeat component z 131 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1141 -->
    <ScalarVariable name="estimateZ132" valueReference="1140" causality="output" variability="continuous" initial="calculated" description="y_est[k+132] (4.3): predicted heartbeat component z 132 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1142 -->
    <ScalarVariable name="estimateZ133" valueReference="1141" causality="output" variability="continuous" initial="calculated" description="y_est[k+133] (4.3): predicted heartbeat component z 133 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1143 -->
    <ScalarVariable name="estimateZ134" valueReference="1142" causality="output" variability="continuous" initial="calculated" description="y_est[k+134] (4.3): predicted heartbeat component z 134 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1144 -->
    <ScalarVariable name="estimateZ135" valueReference="1143" causality="output" variability="continuous" initial="calculated" description="y_est[k+135] (4.3): predicted heartbeat component z 135 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1145 -->
    <ScalarVariable name="estimateZ136" valueReference="1144" causality="output" variability="continuous" initial="calculated" description="y_est[k+136] (4.3): predicted heartbeat component z 136 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1146 -->
    <ScalarVariable name="estimateZ137" valueReference="1145" causality="output" variability="continuous" initial="calculated" description="y_est[k+137] (4.3): predicted heartbeat component z 137 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1147 -->
    <ScalarVariable name="estimateZ138" valueReference="1146" causality="output" variability="continuous" initial="calculated" description="y_est[k+138] (4.3): predicted heartbeat component z 138 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1148 -->
    <ScalarVariable name="estimateZ139" valueReference="1147" causality="output" variability="continuous" initial="calculated" description="y_est[k+139] (4.3): predicted heartbeat component z 139 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1149 -->
    <ScalarVariable name="estimateZ140" valueReference="1148" causality="output" variability="continuous" initial="calculated" description="y_est[k+140] (4.3): predicted heartbeat component z 140 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1150 -->
    <ScalarVariable name="estimateZ141" valueReference="1149" causality="output" variability="continuous" initial="calculated" description="y_est[k+141] (4.3): predicted heartbeat component z 141 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1151 -->
    <ScalarVariable name="estimateZ142" valueReference="1150" causality="output" variability="continuous" initial="calculated" description="y_est[k+142] (4.3): predicted heartbeat component z 142 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1152 -->
    <ScalarVariable name="estimateZ143" valueReference="1151" causality="output" variability="continuous" initial="calculated" description="y_est[k+143] (4.3): predicted heartbeat component z 143 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1153 -->
    <ScalarVariable name="estimateZ144" valueReference="1152" causality="output" variability="continuous" initial="calculated" description="y_est[k+144] (4.3): predicted heartbeat component z 144 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1154 -->
    <ScalarVariable name="estimateZ145" valueReference="1153" causality="output" variability="continuous" initial="calculated" description="y_est[k+145] (4.3): predicted heartbeat component z 145 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1155 -->
    <ScalarVariable name="estimateZ146" valueReference="1154" causality="output" variability="continuous" initial="calculated" description="y_est[k+146] (4.3): predicted heartbeat component z 146 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1156 -->
    <ScalarVariable name="estimateZ147" valueReference="1155" causality="output" variability="continuous" initial="calculated" description="y_est[k+147] (4.3): predicted heartbeat component z 147 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1157 -->
    <ScalarVariable name="estimateZ148" valueReference="1156" causality="output" variability="continuous" initial="calculated" description="y_est[k+148] (4.3): predicted heartbeat component z 148 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1158 -->
    <ScalarVariable name="estimateZ149" valueReference="1157" causality="output" variability="continuous" initial="calculated" description="y_est[k+149] (4.3): predicted heartbeat component z 149 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1159 -->
    <ScalarVariable name="estimateZ150" valueReference="1158" causality="output" variability="continuous" initial="calculated" description="y_est[k+150] (4.3): predicted heartbeat component z 150 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1160 -->
    <ScalarVariable name="estimateZ151" valueReference="1159" causality="output" variability="continuous" initial="calculated" description="y_est[k+151] (4.3): predicted heartbeat component z 151 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1161 -->
    <ScalarVariable name="estimateZ152" valueReference="1160" causality="output" variability="continuous" initial="calculated" description="y_est[k+152] (4.3): predicted heartbeat component z 152 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1162 -->
    <ScalarVariable name="estimateZ153" valueReference="1161" causality="output" variability="continuous" initial="calculated" description="y_est[k+153] (4.3): predicted heartbeat component z 153 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1163 -->
    <ScalarVariable name="estimateZ154" valueReference="1162" causality="output" variability="continuous" initial="calculated" description="y_est[k+154] (4.3): predicted heartbeat component z 154 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1164 -->
    <ScalarVariable name="estimateZ155" valueReference="1163" causality="output" variability="continuous" initial="calculated" description="y_est[k+155] (4.3): predicted heartbeat component z 155 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1165 -->
    <ScalarVariable name="estimateZ156" valueReference="1164" causality="output" variability="continuous" initial="calculated" description="y_est[k+156] (4.3): predicted heartbeat component z 156 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1166 -->
    <ScalarVariable name="estimateZ157" valueReference="1165" causality="output" variability="continuous" initial="calculated" description="y_est[k+157] (4.3): predicted heartbeat component z 157 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1167 -->
    <ScalarVariable name="estimateZ158" valueReference="1166" causality="output" variability="continuous" initial="calculated" description="y_est[k+158] (4.3): predicted heartbeat component z 158 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1168 -->
    <ScalarVariable name="estimateZ159" valueReference="1167" causality="output" variability="continuous" initial="calculated" description="y_est[k+159] (4.3): predicted heartbeat component z 159 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1169 -->
    <ScalarVariable name="estimateZ160" valueReference="1168" causality="output" variability="continuous" initial="calculated" description="y_est[k+160] (4.3): predicted heartbeat component z 160 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1170 -->
    <ScalarVariable name="estimateZ161" valueReference="1169" causality="output" variability="continuous" initial="calculated" description="y_est[k+161] (4.3): predicted heartbeat component z 161 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1171 -->
    <ScalarVariable name="estimateZ162" valueReference="1170" causality="output" variability="continuous" initial="calculated" description="y_est[k+162] (4.3): predicted heartbeat component z 162 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1172 -->
    <ScalarVariable name="estimateZ163" valueReference="1171" causality="output" variability="continuous" initial="calculated" description="y_est[k+163] (4.3): predicted heartbeat component z 163 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1173 -->
    <ScalarVariable name="estimateZ164" valueReference="1172" causality="output" variability="continuous" initial="calculated" description="y_est[k+164] (4.3): predicted heartbeat component z 164 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1174 -->
    <ScalarVariable name="estimateZ165" valueReference="1173" causality="output" variability="continuous" initial="calculated" description="y_est[k+165] (4.3): predicted heartbeat component z 165 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1175 -->
    <ScalarVariable name="estimateZ166" valueReference="1174" causality="output" variability="continuous" initial="calculated" description="y_est[k+166] (4.3): predicted heartbeat component z 166 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1176 -->
    <ScalarVariable name="estimateZ167" valueReference="1175" causality="output" variability="continuous" initial="calculated" description="y_est[k+167] (4.3): predicted heartbeat component z 167 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1177 -->
    <ScalarVariable name="estimateZ168" valueReference="1176" causality="output" variability="continuous" initial="calculated" description="y_est[k+168] (4.3): predicted heartbeat component z 168 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1178 -->
    <ScalarVariable name="estimateZ169" valueReference="1177" causality="output" variability="continuous" initial="calculated" description="y_est[k+169] (4.3): predicted heartbeat component z 169 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1179 -->
    <ScalarVariable name="estimateZ170" valueReference="1178" causality="output" variability="continuous" initial="calculated" description="y_est[k+170] (4.3): predicted heartbeat component z 170 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1180 -->
    <ScalarVariable name="estimateZ171" valueReference="1179" causality="output" variability="continuous" initial="calculated" description="y_est[k+171] (4.3): predicted heartbeat component z 171 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1181 -->
    <ScalarVariable name="estimateZ172" valueReference="1180" causality="output" variability="continuous" initial="calculated" description="y_est[k+172] (4.3): predicted heartbeat component z 172 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1182 -->
    <ScalarVariable name="estimateZ173" valueReference="1181" causality="output" variability="continuous" initial="calculated" description="y_est[k+173] (4.3): predicted heartbeat component z 173 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1183 -->
    <ScalarVariable name="estimateZ174" valueReference="1182" causality="output" variability="continuous" initial="calculated" description="y_est[k+174] (4.3): predicted heartbeat component z 174 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1184 -->
    <ScalarVariable name="estimateZ175" valueReference="1183" causality="output" variability="continuous" initial="calculated" description="y_est[k+175] (4.3): predicted heartbeat component z 175 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1185 -->
    <ScalarVariable name="estimateZ176" valueReference="1184" causality="output" variability="continuous" initial="calculated" description="y_est[k+176] (4.3): predicted heartbeat component z 176 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1186 -->
    <ScalarVariable name="estimateZ177" valueReference="1185" causality="output" variability="continuous" initial="calculated" description="y_est[k+177] (4.3): predicted heartbeat component z 177 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1187 -->
    <ScalarVariable name="estimateZ178" valueReference="1186" causality="output" variability="continuous" initial="calculated" description="y_est[k+178] (4.3): predicted heartbeat component z 178 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1188 -->
    <ScalarVariable name="estimateZ179" valueReference="1187" causality="output" variability="continuous" initial="calculated" description="y_est[k+179] (4.3): predicted heartbeat component z 179 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1189 -->
    <ScalarVariable name="estimateZ180" valueReference="1188" causality="output" variability="continuous" initial="calculated" description="y_est[k+180] (4.3): predicted heartbeat component z 180 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1190 -->
    <ScalarVariable name="estimateZ181" valueReference="1189" causality="output" variability="continuous" initial="calculated" description="y_est[k+181] (4.3): predicted heartbeat component z 181 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1191 -->
    <ScalarVariable name="estimateZ182" valueReference="1190" causality="output" variability="continuous" initial="calculated" description="y_est[k+182] (4.3): predicted heartbeat component z 182 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1192 -->
    <ScalarVariable name="estimateZ183" valueReference="1191" causality="output" variability="continuous" initial="calculated" description="y_est[k+183] (4.3): predicted heartbeat component z 183 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1193 -->
    <ScalarVariable name="estimateZ184" valueReference="1192" causality="output" variability="continuous" initial="calculated" description="y_est[k+184] (4.3): predicted heartbeat component z 184 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1194 -->
    <ScalarVariable name="estimateZ185" valueReference="1193" causality="output" variability="continuous" initial="calculated" description="y_est[k+185] (4.3): predicted heartbeat component z 185 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1195 -->
    <ScalarVariable name="estimateZ186" valueReference="1194" causality="output" variability="continuous" initial="calculated" description="y_est[k+186] (4.3): predicted heartbeat component z 186 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1196 -->
    <ScalarVariable name="estimateZ187" valueReference="1195" causality="output" variability="continuous" initial="calculated" description="y_est[k+187] (4.3): predicted heartbeat component z 187 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1197 -->
    <ScalarVariable name="estimateZ188" valueReference="1196" causality="output" variability="continuous" initial="calculated" description="y_est[k+188] (4.3): predicted heartbeat component z 188 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1198 -->
    <ScalarVariable name="estimateZ189" valueReference="1197" causality="output" variability="continuous" initial="calculated" description="y_est[k+189] (4.3): predicted heartbeat component z 189 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1199 -->
    <ScalarVariable name="estimateZ190" valueReference="1198" causality="output" variability="continuous" initial="calculated" description="y_est[k+190] (4.3): predicted heartbeat component z 190 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1200 -->
    <ScalarVariable name="estimateZ191" valueReference="1199" causality="output" variability="continuous" initial="calculated" description="y_est[k+191] (4.3): predicted heartbeat component z 191 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1201 -->
    <ScalarVariable name="estimateZ192" valueReference="1200" causality="output" variability="continuous" initial="calculated" description="y_est[k+192] (4.3): predicted heartbeat component z 192 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1202 -->
    <ScalarVariable name="estimateZ193" valueReference="1201" causality="output" variability="continuous" initial="calculated" description="y_est[k+193] (4.3): predicted heartbeat component z 193 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1203 -->
    <ScalarVariable name="estimateZ194" valueReference="1202" causality="output" variability="continuous" initial="calculated" description="y_est[k+194] (4.3): predicted heartbeat component z 194 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1204 -->
    <ScalarVariable name="estimateZ195" valueReference="1203" causality="output" variability="continuous" initial="calculated" description="y_est[k+195] (4.3): predicted heartbeat component z 195 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1205 -->
    <ScalarVariable name="estimateZ196" valueReference="1204" causality="output" variability="continuous" initial="calculated" description="y_est[k+196] (4.3): predicted heartbeat component z 196 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1206 -->
    <ScalarVariable name="estimateZ197" valueReference="1205" causality="output" variability="continuous" initial="calculated" description="y_est[k+197] (4.3): predicted heartbeat component z 197 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1207 -->
    <ScalarVariable name="estimateZ198" valueReference="1206" causality="output" variability="continuous" initial="calculated" description="y_est[k+198] (4.3): predicted heartbeat component z 198 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1208 -->
    <ScalarVariable name="estimateZ199" valueReference="1207" causality="output" variability="continuous" initial="calculated" description="y_est[k+199] (4.3): predicted heartbeat component z 199 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1209 -->
    <ScalarVariable name="estimateZ200" valueReference="1208" causality="output" variability="continuous" initial="calculated" description="y_est[k+200] (4.3): predicted heartbeat component z 200 samples after the output time (0 beyond T); predicted position = estimate + breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1210 -->
    <ScalarVariable name="breathingX" valueReference="1209" causality="output" variability="continuous" initial="calculated" description="Breathing component x of the last sample: the 10th-order Chebyshev II low-pass of the noise-filtered position (section 5.1), cancelled by feedback (section 3.2)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1211 -->
    <ScalarVariable name="breathingY" valueReference="1210" causality="output" variability="continuous" initial="calculated" description="Breathing component y of the last sample: the 10th-order Chebyshev II low-pass of the noise-filtered position (section 5.1), cancelled by feedback (section 3.2)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1212 -->
    <ScalarVariable name="breathingZ" valueReference="1211" causality="output" variability="continuous" initial="calculated" description="Breathing component z of the last sample: the 10th-order Chebyshev II low-pass of the noise-filtered position (section 5.1), cancelled by feedback (section 3.2)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1213 -->
    <ScalarVariable name="heartbeatX" valueReference="1212" causality="output" variability="continuous" initial="calculated" description="Heartbeat component x of the last sample: noise-filtered position minus breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1214 -->
    <ScalarVariable name="heartbeatY" valueReference="1213" causality="output" variability="continuous" initial="calculated" description="Heartbeat component y of the last sample: noise-filtered position minus breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1215 -->
    <ScalarVariable name="heartbeatZ" valueReference="1214" causality="output" variability="continuous" initial="calculated" description="Heartbeat component z of the last sample: noise-filtered position minus breathing">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1216 -->
    <ScalarVariable name="filteredX" valueReference="1215" causality="output" variability="continuous" initial="calculated" description="Noise-filtered position x of the last sample (2nd-order Chebyshev II low-pass, section 5.1)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1217 -->
    <ScalarVariable name="filteredY" valueReference="1216" causality="output" variability="continuous" initial="calculated" description="Noise-filtered position y of the last sample (2nd-order Chebyshev II low-pass, section 5.1)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1218 -->
    <ScalarVariable name="filteredZ" valueReference="1217" causality="output" variability="continuous" initial="calculated" description="Noise-filtered position z of the last sample (2nd-order Chebyshev II low-pass, section 5.1)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1219 -->
    <ScalarVariable name="period" valueReference="1218" causality="output" variability="continuous" initial="calculated" description="The period N in use (s): constant, ECG-measured, or the adaptive mode's expected R-R interval">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1220 -->
    <ScalarVariable name="confidence" valueReference="1219" causality="output" variability="continuous" initial="calculated" description="Confidence of the estimate (0-1): the ECG detector's confidence divided by 1 + (predictionError / confidenceScale)^2 (the constant and exact modes use 1 for the detector&apos;s)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1221 -->
    <ScalarVariable name="predictionError" valueReference="1220" causality="output" variability="continuous" initial="calculated" description="RMS (3-D, averaged over about one constantPeriod) of the realised one-step error: the estimate of each sample made one sample earlier against its measured value (noise included)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 1222 -->
    <ScalarVariable name="noiseFilterDelay" valueReference="1221" causality="calculatedParameter" variability="fixed" initial="calculated" description="Group delay of the noise filter at 2 Hz, the heartbeat fundamental (s)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1223 -->
    <ScalarVariable name="breathingFilterDelay" valueReference="1222" causality="calculatedParameter" variability="fixed" initial="calculated" description="Group delay of the breathing filter at 0.37 Hz, the breathing frequency of section 2.2 (s)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 1224 -->
    <ScalarVariable name="sampleRate" valueReference="1223" causality="parameter" variability="fixed" initial="exact" description="Control rate: the rate at which the input is sampled and the spacing of the estimates (Hz)">
      <Real unit="Hz" start="2000" min="100" max="20000"/>
    </ScalarVariable>
    <!-- index 1225 -->
    <ScalarVariable name="correctionOrder" valueReference="1224" causality="parameter" variability="fixed" initial="exact" description="Order p of the error correction function f[m] = 1 - (m/T)^p (4.2); 6 in chapter 5">
      <Real unit="1" start="6" min="0.1" max="100"/>
    </ScalarVariable>
    <!-- index 1226 -->
    <ScalarVariable name="constantPeriod" valueReference="1225" causality="parameter" variability="fixed" initial="exact" description="The constant heartbeat period of section 4.1 (s); also the ecg mode's period until the first measured one">
      <Real unit="s" start="0.5" min="0.05" max="5"/>
    </ScalarVariable>
    <!-- index 1227 -->
    <ScalarVariable name="periodMin" valueReference="1226" causality="parameter" variability="fixed" initial="exact" description="Shortest period accepted from the ECG (s); clamped to T + 1 + delay samples">
      <Real unit="s" start="0.3" min="0" max="10"/>
    </ScalarVariable>
    <!-- index 1228 -->
    <ScalarVariable name="periodMax" valueReference="1227" causality="parameter" variability="fixed" initial="exact" description="Longest period accepted from the ECG (s); clamped to bufferLength - 1 samples (1300 samples: 0.6495 s at 2 kHz)">
      <Real unit="s" start="1.5" min="0" max="10"/>
    </ScalarVariable>
    <!-- index 1229 -->
    <ScalarVariable name="noiseEdge" valueReference="1228" causality="parameter" variability="fixed" initial="exact" description="Stop-band edge of the noise low-pass (Hz; 26 Hz in section 5.1)">
      <Real unit="Hz" start="26" min="0.01" max="10000"/>
    </ScalarVariable>
    <!-- index 1230 -->
    <ScalarVariable name="noiseAttenuation" valueReference="1229" causality="parameter" variability="fixed" initial="exact" description="Stop-band attenuation of the noise low-pass (dB; not given in the thesis: 10 dB, the least delay in the pass band for a useful attenuation, see the documentation)">
      <Real unit="dB" start="10" min="0.1" max="200"/>
    </ScalarVariable>
    <!-- index 1231 -->
    <ScalarVariable name="breathingEdge" valueReference="1230" causality="parameter" variability="fixed" initial="exact" description="Stop-band edge of the breathing low-pass (Hz; 1 Hz in section 5.1)">
      <Real unit="Hz" start="1" min="0.01" max="10000"/>
    </ScalarVariable>
    <!-- index 1232 -->
    <ScalarVariable name="breathingAttenuation" valueReference="1231" causality="parameter" variability="fixed" initial="exact" description="Stop-band attenuation of the breathing low-pass (dB; not given in the thesis, see the documentation)">
      <Real unit="dB" start="10" min="0.1" max="200"/>
    </ScalarVariable>
    <!-- index 1233 -->
    <ScalarVariable name="templateGain" valueReference="1232" causality="parameter" variability="fixed" initial="exact" description="adaptive: weight alpha of each completed beat in the beat template">
      <Real unit="1" start="0.15" min="0.0001" max="1"/>
    </ScalarVariable>
    <!-- index 1234 -->
    <ScalarVariable name="levelNoise" valueReference="1233" causality="parameter" variability="fixed" initial="exact" description="adaptive: process noise of the level c per sample (mm^2)">
      <Real unit="mm2" start="1e-8" min="0" max="1e6"/>
    </ScalarVariable>
    <!-- index 1235 -->
    <ScalarVariable name="rateNoise" valueReference="1234" causality="parameter" variability="fixed" initial="exact" description="adaptive: process noise of the level rate per sample ((mm/s)^2)">
      <Real unit="mm2/s2" start="1e-3" min="0" max="1e6"/>
    </ScalarVariable>
    <!-- index 1236 -->
    <ScalarVariable name="gainNoise" valueReference="1235" causality="parameter" variability="fixed" initial="exact" description="adaptive: process noise of the template gain a per sample">
      <Real unit="1" start="1e-7" min="0" max="1e6"/>
    </ScalarVariable>
    <!-- index 1237 -->
    <ScalarVariable name="measurementNoise" valueReference="1236" causality="parameter" variability="fixed" initial="exact" description="adaptive: measurement noise sigma_v (mm)">
      <Real unit="mm" start="0.3" min="1e-6" max="1e3"/>
    </ScalarVariable>
    <!-- index 1238 -->
    <ScalarVariable name="outlierGate" valueReference="1237" causality="parameter" variability="fixed" initial="exact" description="adaptive: innovations beyond this many standard deviations are outliers">
      <Real unit="1" start="4" min="0.1" max="1e3"/>
    </ScalarVariable>
    <!-- index 1239 -->
    <ScalarVariable name="correctionSmoothing" valueReference="1238" causality="parameter" variability="fixed" initial="exact" description="adaptive: smoothing lambda of the averaged innovation that fades out over the horizon">
      <Real unit="1" start="0.9" min="0" max="0.999999"/>
    </ScalarVariable>
    <!-- index 1240 -->
    <ScalarVariable name="confidenceScale" valueReference="1239" causality="parameter" variability="fixed" initial="exact" description="One-step prediction error at which the confidence output halves (mm)">
      <Real unit="mm" start="0.5" min="1e-6" max="1e3"/>
    </ScalarVariable>
    <!-- index 1241 -->
    <ScalarVariable name="mode" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="0 constant: the past cycle at constantPeriod (4.1)-(4.3); 1 ecg: at the ECG-measured period (4.4); 2 adaptive: R-aligned beat template with a Kalman update (ours); 3 exact: the true future from the preview inputs (a baseline, not causal)">
      <Integer start="1" min="0" max="3"/>
    </ScalarVariable>
    <!-- index 1242 -->
    <ScalarVariable name="horizon" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Horizon T (samples; 50 = 25 ms at 2 kHz in chapter 5); estimates beyond T are 0">
      <Integer start="50" min="1" max="200"/>
    </ScalarVariable>
    <!-- index 1243 -->
    <ScalarVariable name="bufferLength" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Length of the FIFO buffer of past samples (1300 = 650 ms at 2 kHz in section 4.4); the longest usable period is bufferLength - 1 samples">
      <Integer start="1300" min="2" max="100000"/>
    </ScalarVariable>
    <!-- index 1244 -->
    <ScalarVariable name="noiseOrder" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="Order of the noise low-pass (2 in section 5.1)">
      <Integer start="2" min="1" max="40"/>
    </ScalarVariable>
    <!-- index 1245 -->
    <ScalarVariable name="breathingOrder" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="Order of the breathing low-pass (10 in section 5.1)">
      <Integer start="10" min="1" max="40"/>
    </ScalarVariable>
    <!-- index 1246 -->
    <ScalarVariable name="qrsCount" valueReference="5" causality="input" variability="discrete" description="EcgDetector qrsCount: a change announces a new R peak at rPeakTime">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 1247 -->
    <ScalarVariable name="periodSamples" valueReference="6" causality="output" variability="discrete" initial="calculated" description="The period N in use (samples)">
      <Integer/>
    </ScalarVariable>
    <!-- index 1248 -->
    <ScalarVariable name="templateInUse" valueReference="0" causality="output" variability="discrete" initial="calculated" description="adaptive mode: true while the estimate comes from the beat template, false while from the past cycle (the one with the smaller realised error over the last 0.25 s at output T/2)">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1249 -->
    <ScalarVariable name="irregular" valueReference="1" causality="input" variability="discrete" description="EcgDetector irregular: while true the ecg mode holds its period and the adaptive mode does not learn">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 1250 -->
    <ScalarVariable name="delayCompensation" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Past-cycle modes: read the past cycle ahead by the noise filter's group delay at 2 Hz (ours; false gives the thesis's equations exactly)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 1251 -->
    <ScalarVariable name="zeroPhaseFile" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="Empty: online (causal) filters. Otherwise a CSV time,x,y,z (s, mm) filtered forward and backward (zero phase, NOT causal: the offline-filtered data set of Table 5.2), whose split replaces the online filters; absolute, or relative to the FMU resources or the working directory">
      <String start=""/>
    </ScalarVariable>
    <!-- index 1252 -->
    <ScalarVariable name="offsetCutoff" valueReference="1240" causality="parameter" variability="fixed" initial="exact" description="Past-cycle modes (ours): cut-off of the first-order low-pass whose output, the slowly changing part of the offset y_err (4.1), is carried over the whole horizon while the rest fades by f[m] (4.2); 0 gives (4.3) exactly">
      <Real unit="Hz" start="2" min="0" max="1000"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies=""/>
      <Unknown index="614" dependencies=""/>
      <Unknown index="615" dependencies=""/>
      <Unknown index="616" dependencies=""/>
      <Unknown index="617" dependencies=""/>
      <Unknown index="618" dependencies=""/>
      <Unknown index="619" dependencies=""/>
      <Unknown index="620" dependencies=""/>
      <Unknown index="621" dependencies=""/>
      <Unknown index="622" dependencies=""/>
      <Unknown index="623" dependencies=""/>
      <Unknown index="624" dependencies=""/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="627" dependencies=""/>
      <Unknown index="628" dependencies=""/>
      <Unknown index="629" dependencies=""/>
      <Unknown index="630" dependencies=""/>
      <Unknown index="631" dependencies=""/>
      <Unknown index="632" dependencies=""/>
      <Unknown index="633" dependencies=""/>
      <Unknown index="634" dependencies=""/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="636" dependencies=""/>
      <Unknown index="637" dependencies=""/>
      <Unknown index="638" dependencies=""/>
      <Unknown index="639" dependencies=""/>
      <Unknown index="640" dependencies=""/>
      <Unknown index="641" dependencies=""/>
      <Unknown index="642" dependencies=""/>
      <Unknown index="643" dependencies=""/>
      <Unknown index="644" dependencies=""/>
      <Unknown index="645" dependencies=""/>
      <Unknown index="646" dependencies=""/>
      <Unknown index="647" dependencies=""/>
      <Unknown index="648" dependencies=""/>
      <Unknown index="649" dependencies=""/>
      <Unknown index="650" dependencies=""/>
      <Unknown index="651" dependencies=""/>
      <Unknown index="652" dependencies=""/>
      <Unknown index="653" dependencies=""/>
      <Unknown index="654" dependencies=""/>
      <Unknown index="655" dependencies=""/>
      <Unknown index="656" dependencies=""/>
      <Unknown index="657" dependencies=""/>
      <Unknown index="658" dependencies=""/>
      <Unknown index="659" dependencies=""/>
      <Unknown index="660" dependencies=""/>
      <Unknown index="661" dependencies=""/>
      <Unknown index="662" dependencies=""/>
      <Unknown index="663" dependencies=""/>
      <Unknown index="664" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
      <Unknown index="669" dependencies=""/>
      <Unknown index="670" dependencies=""/>
      <Unknown index="671" dependencies=""/>
      <Unknown index="672" dependencies=""/>
      <Unknown index="673" dependencies=""/>
      <Unknown index="674" dependencies=""/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies=""/>
      <Unknown index="679" dependencies=""/>
      <Unknown index="680" dependencies=""/>
      <Unknown index="681" dependencies=""/>
      <Unknown index="682" dependencies=""/>
      <Unknown index="683" dependencies=""/>
      <Unknown index="684" dependencies=""/>
      <Unknown index="685" dependencies=""/>
      <Unknown index="686" dependencies=""/>
      <Unknown index="687" dependencies=""/>
      <Unknown index="688" dependencies=""/>
      <Unknown index="689" dependencies=""/>
      <Unknown index="690" dependencies=""/>
      <Unknown index="691" dependencies=""/>
      <Unknown index="692" dependencies=""/>
      <Unknown index="693" dependencies=""/>
      <Unknown index="694" dependencies=""/>
      <Unknown index="695" dependencies=""/>
      <Unknown index="696" dependencies=""/>
      <Unknown index="697" dependencies=""/>
      <Unknown index="698" dependencies=""/>
      <Unknown index="699" dependencies=""/>
      <Unknown index="700" dependencies=""/>
      <Unknown index="701" dependencies=""/>
      <Unknown index="702" dependencies=""/>
      <Unknown index="703" dependencies=""/>
      <Unknown index="704" dependencies=""/>
      <Unknown index="705" dependencies=""/>
      <Unknown index="706" dependencies=""/>
      <Unknown index="707" dependencies=""/>
      <Unknown index="708" dependencies=""/>
      <Unknown index="709" dependencies=""/>
      <Unknown index="710" dependencies=""/>
      <Unknown index="711" dependencies=""/>
      <Unknown index="712" dependencies=""/>
      <Unknown index="713" dependencies=""/>
      <Unknown index="714" dependencies=""/>
      <Unknown index="715" dependencies=""/>
      <Unknown index="716" dependencies=""/>
      <Unknown index="717" dependencies=""/>
      <Unknown index="718" dependencies=""/>
      <Unknown index="719" dependencies=""/>
      <Unknown index="720" dependencies=""/>
      <Unknown index="721" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies=""/>
      <Unknown index="724" dependencies=""/>
      <Unknown index="725" dependencies=""/>
      <Unknown index="726" dependencies=""/>
      <Unknown index="727" dependencies=""/>
      <Unknown index="728" dependencies=""/>
      <Unknown index="729" dependencies=""/>
      <Unknown index="730" dependencies=""/>
      <Unknown index="731" dependencies=""/>
      <Unknown index="732" dependencies=""/>
      <Unknown index="733" dependencies=""/>
      <Unknown index="734" dependencies=""/>
      <Unknown index="735" dependencies=""/>
      <Unknown index="736" dependencies=""/>
      <Unknown index="737" dependencies=""/>
      <Unknown index="738" dependencies=""/>
      <Unknown index="739" dependencies=""/>
      <Unknown index="740" dependencies=""/>
      <Unknown index="741" dependencies=""/>
      <Unknown index="742" dependencies=""/>
      <Unknown index="743" dependencies=""/>
      <Unknown index="744" dependencies=""/>
      <Unknown index="745" dependencies=""/>
      <Unknown index="746" dependencies=""/>
      <Unknown index="747" dependencies=""/>
      <Unknown index="748" dependencies=""/>
      <Unknown index="749" dependencies=""/>
      <Unknown index="750" dependencies=""/>
      <Unknown index="751" dependencies=""/>
      <Unknown index="752" dependencies=""/>
      <Unknown index="753" dependencies=""/>
      <Unknown index="754" dependencies=""/>
      <Unknown index="755" dependencies=""/>
      <Unknown index="756" dependencies=""/>
      <Unknown index="757" dependencies=""/>
      <Unknown index="758" dependencies=""/>
      <Unknown index="759" dependencies=""/>
      <Unknown index="760" dependencies=""/>
      <Unknown index="761" dependencies=""/>
      <Unknown index="762" dependencies=""/>
      <Unknown index="763" dependencies=""/>
      <Unknown index="764" dependencies=""/>
      <Unknown index="765" dependencies=""/>
      <Unknown index="766" dependencies=""/>
      <Unknown index="767" dependencies=""/>
      <Unknown index="768" dependencies=""/>
      <Unknown index="769" dependencies=""/>
      <Unknown index="770" dependencies=""/>
      <Unknown index="771" dependencies=""/>
      <Unknown index="772" dependencies=""/>
      <Unknown index="773" dependencies=""/>
      <Unknown index="774" dependencies=""/>
      <Unknown index="775" dependencies=""/>
      <Unknown index="776" dependencies=""/>
      <Unknown index="777" dependencies=""/>
      <Unknown index="778" dependencies=""/>
      <Unknown index="779" dependencies=""/>
      <Unknown index="780" dependencies=""/>
      <Unknown index="781" dependencies=""/>
      <Unknown index="782" dependencies=""/>
      <Unknown index="783" dependencies=""/>
      <Unknown index="784" dependencies=""/>
      <Unknown index="785" dependencies=""/>
      <Unknown index="786" dependencies=""/>
      <Unknown index="787" dependencies=""/>
      <Unknown index="788" dependencies=""/>
      <Unknown index="789" dependencies=""/>
      <Unknown index="790" dependencies=""/>
      <Unknown index="791" dependencies=""/>
      <Unknown index="792" dependencies=""/>
      <Unknown index="793" dependencies=""/>
      <Unknown index="794" dependencies=""/>
      <Unknown index="795" dependencies=""/>
      <Unknown index="796" dependencies=""/>
      <Unknown index="797" dependencies=""/>
      <Unknown index="798" dependencies=""/>
      <Unknown index="799" dependencies=""/>
      <Unknown index="800" dependencies=""/>
      <Unknown index="801" dependencies=""/>
      <Unknown index="802" dependencies=""/>
      <Unknown index="803" dependencies=""/>
      <Unknown index="804" dependencies=""/>
      <Unknown index="805" dependencies=""/>
      <Unknown index="806" dependencies=""/>
      <Unknown index="807" dependencies=""/>
      <Unknown index="808" dependencies=""/>
      <Unknown index="809" dependencies=""/>
      <Unknown index="810" dependencies=""/>
      <Unknown index="811" dependencies=""/>
      <Unknown index="812" dependencies=""/>
      <Unknown index="813" dependencies=""/>
      <Unknown index="814" dependencies=""/>
      <Unknown index="815" dependencies=""/>
      <Unknown index="816" dependencies=""/>
      <Unknown index="817" dependencies=""/>
      <Unknown index="818" dependencies=""/>
      <Unknown index="819" dependencies=""/>
      <Unknown index="820" dependencies=""/>
      <Unknown index="821" dependencies=""/>
      <Unknown index="822" dependencies=""/>
      <Unknown index="823" dependencies=""/>
      <Unknown index="824" dependencies=""/>
      <Unknown index="825" dependencies=""/>
      <Unknown index="826" dependencies=""/>
      <Unknown index="827" dependencies=""/>
      <Unknown index="828" dependencies=""/>
      <Unknown index="829" dependencies=""/>
      <Unknown index="830" dependencies=""/>
      <Unknown index="831" dependencies=""/>
      <Unknown index="832" dependencies=""/>
      <Unknown index="833" dependencies=""/>
      <Unknown index="834" dependencies=""/>
      <Unknown index="835" dependencies=""/>
      <Unknown index="836" dependencies=""/>
      <Unknown index="837" dependencies=""/>
      <Unknown index="838" dependencies=""/>
      <Unknown index="839" dependencies=""/>
      <Unknown index="840" dependencies=""/>
      <Unknown index="841" dependencies=""/>
      <Unknown index="842" dependencies=""/>
      <Unknown index="843" dependencies=""/>
      <Unknown index="844" dependencies=""/>
      <Unknown index="845" dependencies=""/>
      <Unknown index="846" dependencies=""/>
      <Unknown index="847" dependencies=""/>
      <Unknown index="848" dependencies=""/>
      <Unknown index="849" dependencies=""/>
      <Unknown index="850" dependencies=""/>
      <Unknown index="851" dependencies=""/>
      <Unknown index="852" dependencies=""/>
      <Unknown index="853" dependencies=""/>
      <Unknown index="854" dependencies=""/>
      <Unknown index="855" dependencies=""/>
      <Unknown index="856" dependencies=""/>
      <Unknown index="857" dependencies=""/>
      <Unknown index="858" dependencies=""/>
      <Unknown index="859" dependencies=""/>
      <Unknown index="860" dependencies=""/>
      <Unknown index="861" dependencies=""/>
      <Unknown index="862" dependencies=""/>
      <Unknown index="863" dependencies=""/>
      <Unknown index="864" dependencies=""/>
      <Unknown index="865" dependencies=""/>
      <Unknown index="866" dependencies=""/>
      <Unknown index="867" dependencies=""/>
      <Unknown index="868" dependencies=""/>
      <Unknown index="869" dependencies=""/>
      <Unknown index="870" dependencies=""/>
      <Unknown index="871" dependencies=""/>
      <Unknown index="872" dependencies=""/>
      <Unknown index="873" dependencies=""/>
      <Unknown index="874" dependencies=""/>
      <Unknown index="875" dependencies=""/>
      <Unknown index="876" dependencies=""/>
      <Unknown index="877" dependencies=""/>
      <Unknown index="878" dependencies=""/>
      <Unknown index="879" dependencies=""/>
      <Unknown index="880" dependencies=""/>
      <Unknown index="881" dependencies=""/>
      <Unknown index="882" dependencies=""/>
      <Unknown index="883" dependencies=""/>
      <Unknown index="884" dependencies=""/>
      <Unknown index="885" dependencies=""/>
      <Unknown index="886" dependencies=""/>
      <Unknown index="887" dependencies=""/>
      <Unknown index="888" dependencies=""/>
      <Unknown index="889" dependencies=""/>
      <Unknown index="890" dependencies=""/>
      <Unknown index="891" dependencies=""/>
      <Unknown index="892" dependencies=""/>
      <Unknown index="893" dependencies=""/>
      <Unknown index="894" dependencies=""/>
      <Unknown index="895" dependencies=""/>
      <Unknown index="896" dependencies=""/>
      <Unknown index="897" dependencies=""/>
      <Unknown index="898" dependencies=""/>
      <Unknown index="899" dependencies=""/>
      <Unknown index="900" dependencies=""/>
      <Unknown index="901" dependencies=""/>
      <Unknown index="902" dependencies=""/>
      <Unknown index="903" dependencies=""/>
      <Unknown index="904" dependencies=""/>
      <Unknown index="905" dependencies=""/>
      <Unknown index="906" dependencies=""/>
      <Unknown index="907" dependencies=""/>
      <Unknown index="908" dependencies=""/>
      <Unknown index="909" dependencies=""/>
      <Unknown index="910" dependencies=""/>
      <Unknown index="911" dependencies=""/>
      <Unknown index="912" dependencies=""/>
      <Unknown index="913" dependencies=""/>
      <Unknown index="914" dependencies=""/>
      <Unknown index="915" dependencies=""/>
      <Unknown index="916" dependencies=""/>
      <Unknown index="917" dependencies=""/>
      <Unknown index="918" dependencies=""/>
      <Unknown index="919" dependencies=""/>
      <Unknown index="920" dependencies=""/>
      <Unknown index="921" dependencies=""/>
      <Unknown index="922" dependencies=""/>
      <Unknown index="923" dependencies=""/>
      <Unknown index="924" dependencies=""/>
      <Unknown index="925" dependencies=""/>
      <Unknown index="926" dependencies=""/>
      <Unknown index="927" dependencies=""/>
      <Unknown index="928" dependencies=""/>
      <Unknown index="929" dependencies=""/>
      <Unknown index="930" dependencies=""/>
      <Unknown index="931" dependencies=""/>
      <Unknown index="932" dependencies=""/>
      <Unknown index="933" dependencies=""/>
      <Unknown index="934" dependencies=""/>
      <Unknown index="935" dependencies=""/>
      <Unknown index="936" dependencies=""/>
      <Unknown index="937" dependencies=""/>
      <Unknown index="938" dependencies=""/>
      <Unknown index="939" dependencies=""/>
      <Unknown index="940" dependencies=""/>
      <Unknown index="941" dependencies=""/>
      <Unknown index="942" dependencies=""/>
      <Unknown index="943" dependencies=""/>
      <Unknown index="944" dependencies=""/>
      <Unknown index="945" dependencies=""/>
      <Unknown index="946" dependencies=""/>
      <Unknown index="947" dependencies=""/>
      <Unknown index="948" dependencies=""/>
      <Unknown index="949" dependencies=""/>
      <Unknown index="950" dependencies=""/>
      <Unknown index="951" dependencies=""/>
      <Unknown index="952" dependencies=""/>
      <Unknown index="953" dependencies=""/>
      <Unknown index="954" dependencies=""/>
      <Unknown index="955" dependencies=""/>
      <Unknown index="956" dependencies=""/>
      <Unknown index="957" dependencies=""/>
      <Unknown index="958" dependencies=""/>
      <Unknown index="959" dependencies=""/>
      <Unknown index="960" dependencies=""/>
      <Unknown index="961" dependencies=""/>
      <Unknown index="962" dependencies=""/>
      <Unknown index="963" dependencies=""/>
      <Unknown index="964" dependencies=""/>
      <Unknown index="965" dependencies=""/>
      <Unknown index="966" dependencies=""/>
      <Unknown index="967" dependencies=""/>
      <Unknown index="968" dependencies=""/>
      <Unknown index="969" dependencies=""/>
      <Unknown index="970" dependencies=""/>
      <Unknown index="971" dependencies=""/>
      <Unknown index="972" dependencies=""/>
      <Unknown index="973" dependencies=""/>
      <Unknown index="974" dependencies=""/>
      <Unknown index="975" dependencies=""/>
      <Unknown index="976" dependencies=""/>
      <Unknown index="977" dependencies=""/>
      <Unknown index="978" dependencies=""/>
      <Unknown index="979" dependencies=""/>
      <Unknown index="980" dependencies=""/>
      <Unknown index="981" dependencies=""/>
      <Unknown index="982" dependencies=""/>
      <Unknown index="983" dependencies=""/>
      <Unknown index="984" dependencies=""/>
      <Unknown index="985" dependencies=""/>
      <Unknown index="986" dependencies=""/>
      <Unknown index="987" dependencies=""/>
      <Unknown index="988" dependencies=""/>
      <Unknown index="989" dependencies=""/>
      <Unknown index="990" dependencies=""/>
      <Unknown index="991" dependencies=""/>
      <Unknown index="992" dependencies=""/>
      <Unknown index="993" dependencies=""/>
      <Unknown index="994" dependencies=""/>
      <Unknown index="995" dependencies=""/>
      <Unknown index="996" dependencies=""/>
      <Unknown index="997" dependencies=""/>
      <Unknown index="998" dependencies=""/>
      <Unknown index="999" dependencies=""/>
      <Unknown index="1000" dependencies=""/>
      <Unknown index="1001" dependencies=""/>
      <Unknown index="1002" dependencies=""/>
      <Unknown index="1003" dependencies=""/>
      <Unknown index="1004" dependencies=""/>
      <Unknown index="1005" dependencies=""/>
      <Unknown index="1006" dependencies=""/>
      <Unknown index="1007" dependencies=""/>
      <Unknown index="1008" dependencies=""/>
      <Unknown index="1009" dependencies=""/>
      <Unknown index="1010" dependencies=""/>
      <Unknown index="1011" dependencies=""/>
      <Unknown index="1012" dependencies=""/>
      <Unknown index="1013" dependencies=""/>
      <Unknown index="1014" dependencies=""/>
      <Unknown index="1015" dependencies=""/>
      <Unknown index="1016" dependencies=""/>
      <Unknown index="1017" dependencies=""/>
      <Unknown index="1018" dependencies=""/>
      <Unknown index="1019" dependencies=""/>
      <Unknown index="1020" dependencies=""/>
      <Unknown index="1021" dependencies=""/>
      <Unknown index="1022" dependencies=""/>
      <Unknown index="1023" dependencies=""/>
      <Unknown index="1024" dependencies=""/>
      <Unknown index="1025" dependencies=""/>
      <Unknown index="1026" dependencies=""/>
      <Unknown index="1027" dependencies=""/>
      <Unknown index="1028" dependencies=""/>
      <Unknown index="1029" dependencies=""/>
      <Unknown index="1030" dependencies=""/>
      <Unknown index="1031" dependencies=""/>
      <Unknown index="1032" dependencies=""/>
      <Unknown index="1033" dependencies=""/>
      <Unknown index="1034" dependencies=""/>
      <Unknown index="1035" dependencies=""/>
      <Unknown index="1036" dependencies=""/>
      <Unknown index="1037" dependencies=""/>
      <Unknown index="1038" dependencies=""/>
      <Unknown index="1039" dependencies=""/>
      <Unknown index="1040" dependencies=""/>
      <Unknown index="1041" dependencies=""/>
      <Unknown index="1042" dependencies=""/>
      <Unknown index="1043" dependencies=""/>
      <Unknown index="1044" dependencies=""/>
      <Unknown index="1045" dependencies=""/>
      <Unknown index="1046" dependencies=""/>
      <Unknown index="1047" dependencies=""/>
      <Unknown index="1048" dependencies=""/>
      <Unknown index="1049" dependencies=""/>
      <Unknown index="1050" dependencies=""/>
      <Unknown index="1051" dependencies=""/>
      <Unknown index="1052" dependencies=""/>
      <Unknown index="1053" dependencies=""/>
      <Unknown index="1054" dependencies=""/>
      <Unknown index="1055" dependencies=""/>
      <Unknown index="1056" dependencies=""/>
      <Unknown index="1057" dependencies=""/>
      <Unknown index="1058" dependencies=""/>
      <Unknown index="1059" dependencies=""/>
      <Unknown index="1060" dependencies=""/>
      <Unknown index="1061" dependencies=""/>
      <Unknown index="1062" dependencies=""/>
      <Unknown index="1063" dependencies=""/>
      <Unknown index="1064" dependencies=""/>
      <Unknown index="1065" dependencies=""/>
      <Unknown index="1066" dependencies=""/>
      <Unknown index="1067" dependencies=""/>
      <Unknown index="1068" dependencies=""/>
      <Unknown index="1069" dependencies=""/>
      <Unknown index="1070" dependencies=""/>
      <Unknown index="1071" dependencies=""/>
      <Unknown index="1072" dependencies=""/>
      <Unknown index="1073" dependencies=""/>
      <Unknown index="1074" dependencies=""/>
      <Unknown index="1075" dependencies=""/>
      <Unknown index="1076" dependencies=""/>
      <Unknown index="1077" dependencies=""/>
      <Unknown index="1078" dependencies=""/>
      <Unknown index="1079" dependencies=""/>
      <Unknown index="1080" dependencies=""/>
      <Unknown index="1081" dependencies=""/>
      <Unknown index="1082" dependencies=""/>
      <Unknown index="1083" dependencies=""/>
      <Unknown index="1084" dependencies=""/>
      <Unknown index="1085" dependencies=""/>
      <Unknown index="1086" dependencies=""/>
      <Unknown index="1087" dependencies=""/>
      <Unknown index="1088" dependencies=""/>
      <Unknown index="1089" dependencies=""/>
      <Unknown index="1090" dependencies=""/>
      <Unknown index="1091" dependencies=""/>
      <Unknown index="1092" dependencies=""/>
      <Unknown index="1093" dependencies=""/>
      <Unknown index="1094" dependencies=""/>
      <Unknown index="1095" dependencies=""/>
      <Unknown index="1096" dependencies=""/>
      <Unknown index="1097" dependencies=""/>
      <Unknown index="1098" dependencies=""/>
      <Unknown index="1099" dependencies=""/>
      <Unknown index="1100" dependencies=""/>
      <Unknown index="1101" dependencies=""/>
      <Unknown index="1102" dependencies=""/>
      <Unknown index="1103" dependencies=""/>
      <Unknown index="1104" dependencies=""/>
      <Unknown index="1105" dependencies=""/>
      <Unknown index="1106" dependencies=""/>
      <Unknown index="1107" dependencies=""/>
      <Unknown index="1108" dependencies=""/>
      <Unknown index="1109" dependencies=""/>
      <Unknown index="1110" dependencies=""/>
      <Unknown index="1111" dependencies=""/>
      <Unknown index="1112" dependencies=""/>
      <Unknown index="1113" dependencies=""/>
      <Unknown index="1114" dependencies=""/>
      <Unknown index="1115" dependencies=""/>
      <Unknown index="1116" dependencies=""/>
      <Unknown index="1117" dependencies=""/>
      <Unknown index="1118" dependencies=""/>
      <Unknown index="1119" dependencies=""/>
      <Unknown index="1120" dependencies=""/>
      <Unknown index="1121" dependencies=""/>
      <Unknown index="1122" dependencies=""/>
      <Unknown index="1123" dependencies=""/>
      <Unknown index="1124" dependencies=""/>
      <Unknown index="1125" dependencies=""/>
      <Unknown index="1126" dependencies=""/>
      <Unknown index="1127" dependencies=""/>
      <Unknown index="1128" dependencies=""/>
      <Unknown index="1129" dependencies=""/>
      <Unknown index="1130" dependencies=""/>
      <Unknown index="1131" dependencies=""/>
      <Unknown index="1132" dependencies=""/>
      <Unknown index="1133" dependencies=""/>
      <Unknown index="1134" dependencies=""/>
      <Unknown index="1135" dependencies=""/>
      <Unknown index="1136" dependencies=""/>
      <Unknown index="1137" dependencies=""/>
      <Unknown index="1138" dependencies=""/>
      <Unknown index="1139" dependencies=""/>
      <Unknown index="1140" dependencies=""/>
      <Unknown index="1141" dependencies=""/>
      <Unknown index="1142" dependencies=""/>
      <Unknown index="1143" dependencies=""/>
      <Unknown index="1144" dependencies=""/>
      <Unknown index="1145" dependencies=""/>
      <Unknown index="1146" dependencies=""/>
      <Unknown index="1147" dependencies=""/>
      <Unknown index="1148" dependencies=""/>
      <Unknown index="1149" dependencies=""/>
      <Unknown index="1150" dependencies=""/>
      <Unknown index="1151" dependencies=""/>
      <Unknown index="1152" dependencies=""/>
      <Unknown index="1153" dependencies=""/>
      <Unknown index="1154" dependencies=""/>
      <Unknown index="1155" dependencies=""/>
      <Unknown index="1156" dependencies=""/>
      <Unknown index="1157" dependencies=""/>
      <Unknown index="1158" dependencies=""/>
      <Unknown index="1159" dependencies=""/>
      <Unknown index="1160" dependencies=""/>
      <Unknown index="1161" dependencies=""/>
      <Unknown index="1162" dependencies=""/>
      <Unknown index="1163" dependencies=""/>
      <Unknown index="1164" dependencies=""/>
      <Unknown index="1165" dependencies=""/>
      <Unknown index="1166" dependencies=""/>
      <Unknown index="1167" dependencies=""/>
      <Unknown index="1168" dependencies=""/>
      <Unknown index="1169" dependencies=""/>
      <Unknown index="1170" dependencies=""/>
      <Unknown index="1171" dependencies=""/>
      <Unknown index="1172" dependencies=""/>
      <Unknown index="1173" dependencies=""/>
      <Unknown index="1174" dependencies=""/>
      <Unknown index="1175" dependencies=""/>
      <Unknown index="1176" dependencies=""/>
      <Unknown index="1177" dependencies=""/>
      <Unknown index="1178" dependencies=""/>
      <Unknown index="1179" dependencies=""/>
      <Unknown index="1180" dependencies=""/>
      <Unknown index="1181" dependencies=""/>
      <Unknown index="1182" dependencies=""/>
      <Unknown index="1183" dependencies=""/>
      <Unknown index="1184" dependencies=""/>
      <Unknown index="1185" dependencies=""/>
      <Unknown index="1186" dependencies=""/>
      <Unknown index="1187" dependencies=""/>
      <Unknown index="1188" dependencies=""/>
      <Unknown index="1189" dependencies=""/>
      <Unknown index="1190" dependencies=""/>
      <Unknown index="1191" dependencies=""/>
      <Unknown index="1192" dependencies=""/>
      <Unknown index="1193" dependencies=""/>
      <Unknown index="1194" dependencies=""/>
      <Unknown index="1195" dependencies=""/>
      <Unknown index="1196" dependencies=""/>
      <Unknown index="1197" dependencies=""/>
      <Unknown index="1198" dependencies=""/>
      <Unknown index="1199" dependencies=""/>
      <Unknown index="1200" dependencies=""/>
      <Unknown index="1201" dependencies=""/>
      <Unknown index="1202" dependencies=""/>
      <Unknown index="1203" dependencies=""/>
      <Unknown index="1204" dependencies=""/>
      <Unknown index="1205" dependencies=""/>
      <Unknown index="1206" dependencies=""/>
      <Unknown index="1207" dependencies=""/>
      <Unknown index="1208" dependencies=""/>
      <Unknown index="1209" dependencies=""/>
      <Unknown index="1210" dependencies=""/>
      <Unknown index="1211" dependencies=""/>
      <Unknown index="1212" dependencies=""/>
      <Unknown index="1213" dependencies=""/>
      <Unknown index="1214" dependencies=""/>
      <Unknown index="1215" dependencies=""/>
      <Unknown index="1216" dependencies=""/>
      <Unknown index="1217" dependencies=""/>
      <Unknown index="1218" dependencies=""/>
      <Unknown index="1219" dependencies=""/>
      <Unknown index="1220" dependencies=""/>
      <Unknown index="1221" dependencies=""/>
      <Unknown index="1247" dependencies=""/>
      <Unknown index="1248" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies=""/>
      <Unknown index="614" dependencies=""/>
      <Unknown index="615" dependencies=""/>
      <Unknown index="616" dependencies=""/>
      <Unknown index="617" dependencies=""/>
      <Unknown index="618" dependencies=""/>
      <Unknown index="619" dependencies=""/>
      <Unknown index="620" dependencies=""/>
      <Unknown index="621" dependencies=""/>
      <Unknown index="622" dependencies=""/>
      <Unknown index="623" dependencies=""/>
      <Unknown index="624" dependencies=""/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="627" dependencies=""/>
      <Unknown index="628" dependencies=""/>
      <Unknown index="629" dependencies=""/>
      <Unknown index="630" dependencies=""/>
      <Unknown index="631" dependencies=""/>
      <Unknown index="632" dependencies=""/>
      <Unknown index="633" dependencies=""/>
      <Unknown index="634" dependencies=""/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="636" dependencies=""/>
      <Unknown index="637" dependencies=""/>
      <Unknown index="638" dependencies=""/>
      <Unknown index="639" dependencies=""/>
      <Unknown index="640" dependencies=""/>
      <Unknown index="641" dependencies=""/>
      <Unknown index="642" dependencies=""/>
      <Unknown index="643" dependencies=""/>
      <Unknown index="644" dependencies=""/>
      <Unknown index="645" dependencies=""/>
      <Unknown index="646" dependencies=""/>
      <Unknown index="647" dependencies=""/>
      <Unknown index="648" dependencies=""/>
      <Unknown index="649" dependencies=""/>
      <Unknown index="650" dependencies=""/>
      <Unknown index="651" dependencies=""/>
      <Unknown index="652" dependencies=""/>
      <Unknown index="653" dependencies=""/>
      <Unknown index="654" dependencies=""/>
      <Unknown index="655" dependencies=""/>
      <Unknown index="656" dependencies=""/>
      <Unknown index="657" dependencies=""/>
      <Unknown index="658" dependencies=""/>
      <Unknown index="659" dependencies=""/>
      <Unknown index="660" dependencies=""/>
      <Unknown index="661" dependencies=""/>
      <Unknown index="662" dependencies=""/>
      <Unknown index="663" dependencies=""/>
      <Unknown index="664" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
      <Unknown index="669" dependencies=""/>
      <Unknown index="670" dependencies=""/>
      <Unknown index="671" dependencies=""/>
      <Unknown index="672" dependencies=""/>
      <Unknown index="673" dependencies=""/>
      <Unknown index="674" dependencies=""/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies=""/>
      <Unknown index="679" dependencies=""/>
      <Unknown index="680" dependencies=""/>
      <Unknown index="681" dependencies=""/>
      <Unknown index="682" dependencies=""/>
      <Unknown index="683" dependencies=""/>
      <Unknown index="684" dependencies=""/>
      <Unknown index="685" dependencies=""/>
      <Unknown index="686" dependencies=""/>
      <Unknown index="687" dependencies=""/>
      <Unknown index="688" dependencies=""/>
      <Unknown index="689" dependencies=""/>
      <Unknown index="690" dependencies=""/>
      <Unknown index="691" dependencies=""/>
      <Unknown index="692" dependencies=""/>
      <Unknown index="693" dependencies=""/>
      <Unknown index="694" dependencies=""/>
      <Unknown index="695" dependencies=""/>
      <Unknown index="696" dependencies=""/>
      <Unknown index="697" dependencies=""/>
      <Unknown index="698" dependencies=""/>
      <Unknown index="699" dependencies=""/>
      <Unknown index="700" dependencies=""/>
      <Unknown index="701" dependencies=""/>
      <Unknown index="702" dependencies=""/>
      <Unknown index="703" dependencies=""/>
      <Unknown index="704" dependencies=""/>
      <Unknown index="705" dependencies=""/>
      <Unknown index="706" dependencies=""/>
      <Unknown index="707" dependencies=""/>
      <Unknown index="708" dependencies=""/>
      <Unknown index="709" dependencies=""/>
      <Unknown index="710" dependencies=""/>
      <Unknown index="711" dependencies=""/>
      <Unknown index="712" dependencies=""/>
      <Unknown index="713" dependencies=""/>
      <Unknown index="714" dependencies=""/>
      <Unknown index="715" dependencies=""/>
      <Unknown index="716" dependencies=""/>
      <Unknown index="717" dependencies=""/>
      <Unknown index="718" dependencies=""/>
      <Unknown index="719" dependencies=""/>
      <Unknown index="720" dependencies=""/>
      <Unknown index="721" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies=""/>
      <Unknown index="724" dependencies=""/>
      <Unknown index="725" dependencies=""/>
      <Unknown index="726" dependencies=""/>
      <Unknown index="727" dependencies=""/>
      <Unknown index="728" dependencies=""/>
      <Unknown index="729" dependencies=""/>
      <Unknown index="730" dependencies=""/>
      <Unknown index="731" dependencies=""/>
      <Unknown index="732" dependencies=""/>
      <Unknown index="733" dependencies=""/>
      <Unknown index="734" dependencies=""/>
      <Unknown index="735" dependencies=""/>
      <Unknown index="736" dependencies=""/>
      <Unknown index="737" dependencies=""/>
      <Unknown index="738" dependencies=""/>
      <Unknown index="739" dependencies=""/>
      <Unknown index="740" dependencies=""/>
      <Unknown index="741" dependencies=""/>
      <Unknown index="742" dependencies=""/>
      <Unknown index="743" dependencies=""/>
      <Unknown index="744" dependencies=""/>
      <Unknown index="745" dependencies=""/>
      <Unknown index="746" dependencies=""/>
      <Unknown index="747" dependencies=""/>
      <Unknown index="748" dependencies=""/>
      <Unknown index="749" dependencies=""/>
      <Unknown index="750" dependencies=""/>
      <Unknown index="751" dependencies=""/>
      <Unknown index="752" dependencies=""/>
      <Unknown index="753" dependencies=""/>
      <Unknown index="754" dependencies=""/>
      <Unknown index="755" dependencies=""/>
      <Unknown index="756" dependencies=""/>
      <Unknown index="757" dependencies=""/>
      <Unknown index="758" dependencies=""/>
      <Unknown index="759" dependencies=""/>
      <Unknown index="760" dependencies=""/>
      <Unknown index="761" dependencies=""/>
      <Unknown index="762" dependencies=""/>
      <Unknown index="763" dependencies=""/>
      <Unknown index="764" dependencies=""/>
      <Unknown index="765" dependencies=""/>
      <Unknown index="766" dependencies=""/>
      <Unknown index="767" dependencies=""/>
      <Unknown index="768" dependencies=""/>
      <Unknown index="769" dependencies=""/>
      <Unknown index="770" dependencies=""/>
      <Unknown index="771" dependencies=""/>
      <Unknown index="772" dependencies=""/>
      <Unknown index="773" dependencies=""/>
      <Unknown index="774" dependencies=""/>
      <Unknown index="775" dependencies=""/>
      <Unknown index="776" dependencies=""/>
      <Unknown index="777" dependencies=""/>
      <Unknown index="778" dependencies=""/>
      <Unknown index="779" dependencies=""/>
      <Unknown index="780" dependencies=""/>
      <Unknown index="781" dependencies=""/>
      <Unknown index="782" dependencies=""/>
      <Unknown index="783" dependencies=""/>
      <Unknown index="784" dependencies=""/>
      <Unknown index="785" dependencies=""/>
      <Unknown index="786" dependencies=""/>
      <Unknown index="787" dependencies=""/>
      <Unknown index="788" dependencies=""/>
      <Unknown index="789" dependencies=""/>
      <Unknown index="790" dependencies=""/>
      <Unknown index="791" dependencies=""/>
      <Unknown index="792" dependencies=""/>
      <Unknown index="793" dependencies=""/>
      <Unknown index="794" dependencies=""/>
      <Unknown index="795" dependencies=""/>
      <Unknown index="796" dependencies=""/>
      <Unknown index="797" dependencies=""/>
      <Unknown index="798" dependencies=""/>
      <Unknown index="799" dependencies=""/>
      <Unknown index="800" dependencies=""/>
      <Unknown index="801" dependencies=""/>
      <Unknown index="802" dependencies=""/>
      <Unknown index="803" dependencies=""/>
      <Unknown index="804" dependencies=""/>
      <Unknown index="805" dependencies=""/>
      <Unknown index="806" dependencies=""/>
      <Unknown index="807" dependencies=""/>
      <Unknown index="808" dependencies=""/>
      <Unknown index="809" dependencies=""/>
      <Unknown index="810" dependencies=""/>
      <Unknown index="811" dependencies=""/>
      <Unknown index="812" dependencies=""/>
      <Unknown index="813" dependencies=""/>
      <Unknown index="814" dependencies=""/>
      <Unknown index="815" dependencies=""/>
      <Unknown index="816" dependencies=""/>
      <Unknown index="817" dependencies=""/>
      <Unknown index="818" dependencies=""/>
      <Unknown index="819" dependencies=""/>
      <Unknown index="820" dependencies=""/>
      <Unknown index="821" dependencies=""/>
      <Unknown index="822" dependencies=""/>
      <Unknown index="823" dependencies=""/>
      <Unknown index="824" dependencies=""/>
      <Unknown index="825" dependencies=""/>
      <Unknown index="826" dependencies=""/>
      <Unknown index="827" dependencies=""/>
      <Unknown index="828" dependencies=""/>
      <Unknown index="829" dependencies=""/>
      <Unknown index="830" dependencies=""/>
      <Unknown index="831" dependencies=""/>
      <Unknown index="832" dependencies=""/>
      <Unknown index="833" dependencies=""/>
      <Unknown index="834" dependencies=""/>
      <Unknown index="835" dependencies=""/>
      <Unknown index="836" dependencies=""/>
      <Unknown index="837" dependencies=""/>
      <Unknown index="838" dependencies=""/>
      <Unknown index="839" dependencies=""/>
      <Unknown index="840" dependencies=""/>
      <Unknown index="841" dependencies=""/>
      <Unknown index="842" dependencies=""/>
      <Unknown index="843" dependencies=""/>
      <Unknown index="844" dependencies=""/>
      <Unknown index="845" dependencies=""/>
      <Unknown index="846" dependencies=""/>
      <Unknown index="847" dependencies=""/>
      <Unknown index="848" dependencies=""/>
      <Unknown index="849" dependencies=""/>
      <Unknown index="850" dependencies=""/>
      <Unknown index="851" dependencies=""/>
      <Unknown index="852" dependencies=""/>
      <Unknown index="853" dependencies=""/>
      <Unknown index="854" dependencies=""/>
      <Unknown index="855" dependencies=""/>
      <Unknown index="856" dependencies=""/>
      <Unknown index="857" dependencies=""/>
      <Unknown index="858" dependencies=""/>
      <Unknown index="859" dependencies=""/>
      <Unknown index="860" dependencies=""/>
      <Unknown index="861" dependencies=""/>
      <Unknown index="862" dependencies=""/>
      <Unknown index="863" dependencies=""/>
      <Unknown index="864" dependencies=""/>
      <Unknown index="865" dependencies=""/>
      <Unknown index="866" dependencies=""/>
      <Unknown index="867" dependencies=""/>
      <Unknown index="868" dependencies=""/>
      <Unknown index="869" dependencies=""/>
      <Unknown index="870" dependencies=""/>
      <Unknown index="871" dependencies=""/>
      <Unknown index="872" dependencies=""/>
      <Unknown index="873" dependencies=""/>
      <Unknown index="874" dependencies=""/>
      <Unknown index="875" dependencies=""/>
      <Unknown index="876" dependencies=""/>
      <Unknown index="877" dependencies=""/>
      <Unknown index="878" dependencies=""/>
      <Unknown index="879" dependencies=""/>
      <Unknown index="880" dependencies=""/>
      <Unknown index="881" dependencies=""/>
      <Unknown index="882" dependencies=""/>
      <Unknown index="883" dependencies=""/>
      <Unknown index="884" dependencies=""/>
      <Unknown index="885" dependencies=""/>
      <Unknown index="886" dependencies=""/>
      <Unknown index="887" dependencies=""/>
      <Unknown index="888" dependencies=""/>
      <Unknown index="889" dependencies=""/>
      <Unknown index="890" dependencies=""/>
      <Unknown index="891" dependencies=""/>
      <Unknown index="892" dependencies=""/>
      <Unknown index="893" dependencies=""/>
      <Unknown index="894" dependencies=""/>
      <Unknown index="895" dependencies=""/>
      <Unknown index="896" dependencies=""/>
      <Unknown index="897" dependencies=""/>
      <Unknown index="898" dependencies=""/>
      <Unknown index="899" dependencies=""/>
      <Unknown index="900" dependencies=""/>
      <Unknown index="901" dependencies=""/>
      <Unknown index="902" dependencies=""/>
      <Unknown index="903" dependencies=""/>
      <Unknown index="904" dependencies=""/>
      <Unknown index="905" dependencies=""/>
      <Unknown index="906" dependencies=""/>
      <Unknown index="907" dependencies=""/>
      <Unknown index="908" dependencies=""/>
      <Unknown index="909" dependencies=""/>
      <Unknown index="910" dependencies=""/>
      <Unknown index="911" dependencies=""/>
      <Unknown index="912" dependencies=""/>
      <Unknown index="913" dependencies=""/>
      <Unknown index="914" dependencies=""/>
      <Unknown index="915" dependencies=""/>
      <Unknown index="916" dependencies=""/>
      <Unknown index="917" dependencies=""/>
      <Unknown index="918" dependencies=""/>
      <Unknown index="919" dependencies=""/>
      <Unknown index="920" dependencies=""/>
      <Unknown index="921" dependencies=""/>
      <Unknown index="922" dependencies=""/>
      <Unknown index="923" dependencies=""/>
      <Unknown index="924" dependencies=""/>
      <Unknown index="925" dependencies=""/>
      <Unknown index="926" dependencies=""/>
      <Unknown index="927" dependencies=""/>
      <Unknown index="928" dependencies=""/>
      <Unknown index="929" dependencies=""/>
      <Unknown index="930" dependencies=""/>
      <Unknown index="931" dependencies=""/>
      <Unknown index="932" dependencies=""/>
      <Unknown index="933" dependencies=""/>
      <Unknown index="934" dependencies=""/>
      <Unknown index="935" dependencies=""/>
      <Unknown index="936" dependencies=""/>
      <Unknown index="937" dependencies=""/>
      <Unknown index="938" dependencies=""/>
      <Unknown index="939" dependencies=""/>
      <Unknown index="940" dependencies=""/>
      <Unknown index="941" dependencies=""/>
      <Unknown index="942" dependencies=""/>
      <Unknown index="943" dependencies=""/>
      <Unknown index="944" dependencies=""/>
      <Unknown index="945" dependencies=""/>
      <Unknown index="946" dependencies=""/>
      <Unknown index="947" dependencies=""/>
      <Unknown index="948" dependencies=""/>
      <Unknown index="949" dependencies=""/>
      <Unknown index="950" dependencies=""/>
      <Unknown index="951" dependencies=""/>
      <Unknown index="952" dependencies=""/>
      <Unknown index="953" dependencies=""/>
      <Unknown index="954" dependencies=""/>
      <Unknown index="955" dependencies=""/>
      <Unknown index="956" dependencies=""/>
      <Unknown index="957" dependencies=""/>
      <Unknown index="958" dependencies=""/>
      <Unknown index="959" dependencies=""/>
      <Unknown index="960" dependencies=""/>
      <Unknown index="961" dependencies=""/>
      <Unknown index="962" dependencies=""/>
      <Unknown index="963" dependencies=""/>
      <Unknown index="964" dependencies=""/>
      <Unknown index="965" dependencies=""/>
      <Unknown index="966" dependencies=""/>
      <Unknown index="967" dependencies=""/>
      <Unknown index="968" dependencies=""/>
      <Unknown index="969" dependencies=""/>
      <Unknown index="970" dependencies=""/>
      <Unknown index="971" dependencies=""/>
      <Unknown index="972" dependencies=""/>
      <Unknown index="973" dependencies=""/>
      <Unknown index="974" dependencies=""/>
      <Unknown index="975" dependencies=""/>
      <Unknown index="976" dependencies=""/>
      <Unknown index="977" dependencies=""/>
      <Unknown index="978" dependencies=""/>
      <Unknown index="979" dependencies=""/>
      <Unknown index="980" dependencies=""/>
      <Unknown index="981" dependencies=""/>
      <Unknown index="982" dependencies=""/>
      <Unknown index="983" dependencies=""/>
      <Unknown index="984" dependencies=""/>
      <Unknown index="985" dependencies=""/>
      <Unknown index="986" dependencies=""/>
      <Unknown index="987" dependencies=""/>
      <Unknown index="988" dependencies=""/>
      <Unknown index="989" dependencies=""/>
      <Unknown index="990" dependencies=""/>
      <Unknown index="991" dependencies=""/>
      <Unknown index="992" dependencies=""/>
      <Unknown index="993" dependencies=""/>
      <Unknown index="994" dependencies=""/>
      <Unknown index="995" dependencies=""/>
      <Unknown index="996" dependencies=""/>
      <Unknown index="997" dependencies=""/>
      <Unknown index="998" dependencies=""/>
      <Unknown index="999" dependencies=""/>
      <Unknown index="1000" dependencies=""/>
      <Unknown index="1001" dependencies=""/>
      <Unknown index="1002" dependencies=""/>
      <Unknown index="1003" dependencies=""/>
      <Unknown index="1004" dependencies=""/>
      <Unknown index="1005" dependencies=""/>
      <Unknown index="1006" dependencies=""/>
      <Unknown index="1007" dependencies=""/>
      <Unknown index="1008" dependencies=""/>
      <Unknown index="1009" dependencies=""/>
      <Unknown index="1010" dependencies=""/>
      <Unknown index="1011" dependencies=""/>
      <Unknown index="1012" dependencies=""/>
      <Unknown index="1013" dependencies=""/>
      <Unknown index="1014" dependencies=""/>
      <Unknown index="1015" dependencies=""/>
      <Unknown index="1016" dependencies=""/>
      <Unknown index="1017" dependencies=""/>
      <Unknown index="1018" dependencies=""/>
      <Unknown index="1019" dependencies=""/>
      <Unknown index="1020" dependencies=""/>
      <Unknown index="1021" dependencies=""/>
      <Unknown index="1022" dependencies=""/>
      <Unknown index="1023" dependencies=""/>
      <Unknown index="1024" dependencies=""/>
      <Unknown index="1025" dependencies=""/>
      <Unknown index="1026" dependencies=""/>
      <Unknown index="1027" dependencies=""/>
      <Unknown index="1028" dependencies=""/>
      <Unknown index="1029" dependencies=""/>
      <Unknown index="1030" dependencies=""/>
      <Unknown index="1031" dependencies=""/>
      <Unknown index="1032" dependencies=""/>
      <Unknown index="1033" dependencies=""/>
      <Unknown index="1034" dependencies=""/>
      <Unknown index="1035" dependencies=""/>
      <Unknown index="1036" dependencies=""/>
      <Unknown index="1037" dependencies=""/>
      <Unknown index="1038" dependencies=""/>
      <Unknown index="1039" dependencies=""/>
      <Unknown index="1040" dependencies=""/>
      <Unknown index="1041" dependencies=""/>
      <Unknown index="1042" dependencies=""/>
      <Unknown index="1043" dependencies=""/>
      <Unknown index="1044" dependencies=""/>
      <Unknown index="1045" dependencies=""/>
      <Unknown index="1046" dependencies=""/>
      <Unknown index="1047" dependencies=""/>
      <Unknown index="1048" dependencies=""/>
      <Unknown index="1049" dependencies=""/>
      <Unknown index="1050" dependencies=""/>
      <Unknown index="1051" dependencies=""/>
      <Unknown index="1052" dependencies=""/>
      <Unknown index="1053" dependencies=""/>
      <Unknown index="1054" dependencies=""/>
      <Unknown index="1055" dependencies=""/>
      <Unknown index="1056" dependencies=""/>
      <Unknown index="1057" dependencies=""/>
      <Unknown index="1058" dependencies=""/>
      <Unknown index="1059" dependencies=""/>
      <Unknown index="1060" dependencies=""/>
      <Unknown index="1061" dependencies=""/>
      <Unknown index="1062" dependencies=""/>
      <Unknown index="1063" dependencies=""/>
      <Unknown index="1064" dependencies=""/>
      <Unknown index="1065" dependencies=""/>
      <Unknown index="1066" dependencies=""/>
      <Unknown index="1067" dependencies=""/>
      <Unknown index="1068" dependencies=""/>
      <Unknown index="1069" dependencies=""/>
      <Unknown index="1070" dependencies=""/>
      <Unknown index="1071" dependencies=""/>
      <Unknown index="1072" dependencies=""/>
      <Unknown index="1073" dependencies=""/>
      <Unknown index="1074" dependencies=""/>
      <Unknown index="1075" dependencies=""/>
      <Unknown index="1076" dependencies=""/>
      <Unknown index="1077" dependencies=""/>
      <Unknown index="1078" dependencies=""/>
      <Unknown index="1079" dependencies=""/>
      <Unknown index="1080" dependencies=""/>
      <Unknown index="1081" dependencies=""/>
      <Unknown index="1082" dependencies=""/>
      <Unknown index="1083" dependencies=""/>
      <Unknown index="1084" dependencies=""/>
      <Unknown index="1085" dependencies=""/>
      <Unknown index="1086" dependencies=""/>
      <Unknown index="1087" dependencies=""/>
      <Unknown index="1088" dependencies=""/>
      <Unknown index="1089" dependencies=""/>
      <Unknown index="1090" dependencies=""/>
      <Unknown index="1091" dependencies=""/>
      <Unknown index="1092" dependencies=""/>
      <Unknown index="1093" dependencies=""/>
      <Unknown index="1094" dependencies=""/>
      <Unknown index="1095" dependencies=""/>
      <Unknown index="1096" dependencies=""/>
      <Unknown index="1097" dependencies=""/>
      <Unknown index="1098" dependencies=""/>
      <Unknown index="1099" dependencies=""/>
      <Unknown index="1100" dependencies=""/>
      <Unknown index="1101" dependencies=""/>
      <Unknown index="1102" dependencies=""/>
      <Unknown index="1103" dependencies=""/>
      <Unknown index="1104" dependencies=""/>
      <Unknown index="1105" dependencies=""/>
      <Unknown index="1106" dependencies=""/>
      <Unknown index="1107" dependencies=""/>
      <Unknown index="1108" dependencies=""/>
      <Unknown index="1109" dependencies=""/>
      <Unknown index="1110" dependencies=""/>
      <Unknown index="1111" dependencies=""/>
      <Unknown index="1112" dependencies=""/>
      <Unknown index="1113" dependencies=""/>
      <Unknown index="1114" dependencies=""/>
      <Unknown index="1115" dependencies=""/>
      <Unknown index="1116" dependencies=""/>
      <Unknown index="1117" dependencies=""/>
      <Unknown index="1118" dependencies=""/>
      <Unknown index="1119" dependencies=""/>
      <Unknown index="1120" dependencies=""/>
      <Unknown index="1121" dependencies=""/>
      <Unknown index="1122" dependencies=""/>
      <Unknown index="1123" dependencies=""/>
      <Unknown index="1124" dependencies=""/>
      <Unknown index="1125" dependencies=""/>
      <Unknown index="1126" dependencies=""/>
      <Unknown index="1127" dependencies=""/>
      <Unknown index="1128" dependencies=""/>
      <Unknown index="1129" dependencies=""/>
      <Unknown index="1130" dependencies=""/>
      <Unknown index="1131" dependencies=""/>
      <Unknown index="1132" dependencies=""/>
      <Unknown index="1133" dependencies=""/>
      <Unknown index="1134" dependencies=""/>
      <Unknown index="1135" dependencies=""/>
      <Unknown index="1136" dependencies=""/>
      <Unknown index="1137" dependencies=""/>
      <Unknown index="1138" dependencies=""/>
      <Unknown index="1139" dependencies=""/>
      <Unknown index="1140" dependencies=""/>
      <Unknown index="1141" dependencies=""/>
      <Unknown index="1142" dependencies=""/>
      <Unknown index="1143" dependencies=""/>
      <Unknown index="1144" dependencies=""/>
      <Unknown index="1145" dependencies=""/>
      <Unknown index="1146" dependencies=""/>
      <Unknown index="1147" dependencies=""/>
      <Unknown index="1148" dependencies=""/>
      <Unknown index="1149" dependencies=""/>
      <Unknown index="1150" dependencies=""/>
      <Unknown index="1151" dependencies=""/>
      <Unknown index="1152" dependencies=""/>
      <Unknown index="1153" dependencies=""/>
      <Unknown index="1154" dependencies=""/>
      <Unknown index="1155" dependencies=""/>
      <Unknown index="1156" dependencies=""/>
      <Unknown index="1157" dependencies=""/>
      <Unknown index="1158" dependencies=""/>
      <Unknown index="1159" dependencies=""/>
      <Unknown index="1160" dependencies=""/>
      <Unknown index="1161" dependencies=""/>
      <Unknown index="1162" dependencies=""/>
      <Unknown index="1163" dependencies=""/>
      <Unknown index="1164" dependencies=""/>
      <Unknown index="1165" dependencies=""/>
      <Unknown index="1166" dependencies=""/>
      <Unknown index="1167" dependencies=""/>
      <Unknown index="1168" dependencies=""/>
      <Unknown index="1169" dependencies=""/>
      <Unknown index="1170" dependencies=""/>
      <Unknown index="1171" dependencies=""/>
      <Unknown index="1172" dependencies=""/>
      <Unknown index="1173" dependencies=""/>
      <Unknown index="1174" dependencies=""/>
      <Unknown index="1175" dependencies=""/>
      <Unknown index="1176" dependencies=""/>
      <Unknown index="1177" dependencies=""/>
      <Unknown index="1178" dependencies=""/>
      <Unknown index="1179" dependencies=""/>
      <Unknown index="1180" dependencies=""/>
      <Unknown index="1181" dependencies=""/>
      <Unknown index="1182" dependencies=""/>
      <Unknown index="1183" dependencies=""/>
      <Unknown index="1184" dependencies=""/>
      <Unknown index="1185" dependencies=""/>
      <Unknown index="1186" dependencies=""/>
      <Unknown index="1187" dependencies=""/>
      <Unknown index="1188" dependencies=""/>
      <Unknown index="1189" dependencies=""/>
      <Unknown index="1190" dependencies=""/>
      <Unknown index="1191" dependencies=""/>
      <Unknown index="1192" dependencies=""/>
      <Unknown index="1193" dependencies=""/>
      <Unknown index="1194" dependencies=""/>
      <Unknown index="1195" dependencies=""/>
      <Unknown index="1196" dependencies=""/>
      <Unknown index="1197" dependencies=""/>
      <Unknown index="1198" dependencies=""/>
      <Unknown index="1199" dependencies=""/>
      <Unknown index="1200" dependencies=""/>
      <Unknown index="1201" dependencies=""/>
      <Unknown index="1202" dependencies=""/>
      <Unknown index="1203" dependencies=""/>
      <Unknown index="1204" dependencies=""/>
      <Unknown index="1205" dependencies=""/>
      <Unknown index="1206" dependencies=""/>
      <Unknown index="1207" dependencies=""/>
      <Unknown index="1208" dependencies=""/>
      <Unknown index="1209" dependencies=""/>
      <Unknown index="1210" dependencies=""/>
      <Unknown index="1211" dependencies=""/>
      <Unknown index="1212" dependencies=""/>
      <Unknown index="1213" dependencies=""/>
      <Unknown index="1214" dependencies=""/>
      <Unknown index="1215" dependencies=""/>
      <Unknown index="1216" dependencies=""/>
      <Unknown index="1217" dependencies=""/>
      <Unknown index="1218" dependencies=""/>
      <Unknown index="1219" dependencies=""/>
      <Unknown index="1220" dependencies=""/>
      <Unknown index="1221" dependencies=""/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1247" dependencies=""/>
      <Unknown index="1248" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
