<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="HeartMotion"
  guid="{4cf04478-2aa2-4159-9554-851ed3b4204d}"
  description="3-D motion of a point of interest on the beating heart (breathing + quasi-periodic heartbeat) with a synchronised ECG, after Bebek (2008) section 2.2: synthetic (ECGSYN ECG, RR process with respiratory sinus arrhythmia, beat-driven motion) or replayed (CSV motion, or a WFDB record whose annotated beats drive the motion). The data start at the experiment's start time; states are saved and restored directly (no regeneration), and one doStep generates at most 1e6 data samples."
  author="armc-fmi"
  version="0.1.0"
  generationTool="armc-fmi packager"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="HeartMotion"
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
    <Unit name="mV"><BaseUnit kg="1" m="2" s="-3" A="-1" factor="0.001"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="bpm"><BaseUnit s="-1" factor="0.016666666666666666"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instance life cycle, initialisation, the source read"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error: the call, the variable, the value and the state"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="Every message of every category"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.0005"/>
  <ModelVariables>
    <ScalarVariable name="positionX" valueReference="0" causality="output" variability="continuous" initial="calculated" description="POI position x in the sonomicrometer base frame: breathing + heartbeat + measurement noise and outliers, interpolated from the data samples">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="positionY" valueReference="1" causality="output" variability="continuous" initial="calculated" description="POI position y in the sonomicrometer base frame: breathing + heartbeat + measurement noise and outliers, interpolated from the data samples">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="positionZ" valueReference="2" causality="output" variability="continuous" initial="calculated" description="POI position z in the sonomicrometer base frame: breathing + heartbeat + measurement noise and outliers, interpolated from the data samples">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="breathingX" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Breathing component of the motion, x (noise-free)">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="breathingY" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Breathing component of the motion, y (noise-free)">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="breathingZ" valueReference="5" causality="output" variability="continuous" initial="calculated" description="Breathing component of the motion, z (noise-free)">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="heartbeatX" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Heartbeat component of the motion, x (noise-free)">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="heartbeatY" valueReference="7" causality="output" variability="continuous" initial="calculated" description="Heartbeat component of the motion, y (noise-free)">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="heartbeatZ" valueReference="8" causality="output" variability="continuous" initial="calculated" description="Heartbeat component of the motion, z (noise-free)">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="ecg" valueReference="9" causality="output" variability="continuous" initial="calculated" description="ECG (ECGSYN, or the replayed record channel)">
      <Real unit="mV"/>
    </ScalarVariable>
    <ScalarVariable name="lastRTime" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Ground truth: time of the last R peak (-1: unknown)">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="lastPTime" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Ground truth: time of the last P-wave peak (-1: unknown)">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="lastTTime" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Ground truth: time of the last T-wave peak (-1: unknown)">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="cardiacPhase" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Ground truth: cardiac phase, 0 at the R peak, 2 pi at the next">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="previewX1" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 1 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX2" valueReference="15" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 2 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX3" valueReference="16" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 3 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX4" valueReference="17" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 4 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX5" valueReference="18" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 5 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX6" valueReference="19" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 6 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX7" valueReference="20" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 7 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX8" valueReference="21" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 8 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX9" valueReference="22" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 9 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX10" valueReference="23" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 10 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX11" valueReference="24" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 11 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX12" valueReference="25" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 12 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX13" valueReference="26" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 13 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX14" valueReference="27" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 14 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX15" valueReference="28" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 15 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX16" valueReference="29" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 16 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX17" valueReference="30" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 17 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX18" valueReference="31" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 18 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX19" valueReference="32" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 19 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX20" valueReference="33" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 20 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX21" valueReference="34" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 21 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX22" valueReference="35" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 22 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX23" valueReference="36" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 23 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX24" valueReference="37" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 24 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX25" valueReference="38" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 25 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX26" valueReference="39" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 26 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX27" valueReference="40" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 27 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX28" valueReference="41" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 28 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX29" valueReference="42" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 29 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX30" valueReference="43" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 30 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX31" valueReference="44" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 31 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX32" valueReference="45" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 32 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX33" valueReference="46" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 33 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX34" valueReference="47" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 34 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX35" valueReference="48" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 35 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX36" valueReference="49" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 36 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX37" valueReference="50" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 37 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX38" valueReference="51" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 38 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX39" valueReference="52" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 39 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX40" valueReference="53" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 40 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX41" valueReference="54" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 41 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX42" valueReference="55" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 42 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX43" valueReference="56" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 43 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX44" valueReference="57" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 44 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX45" valueReference="58" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 45 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX46" valueReference="59" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 46 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX47" valueReference="60" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 47 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX48" valueReference="61" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 48 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX49" valueReference="62" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 49 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX50" valueReference="63" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 50 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX51" valueReference="64" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 51 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX52" valueReference="65" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 52 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX53" valueReference="66" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 53 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX54" valueReference="67" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 54 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX55" valueReference="68" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 55 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX56" valueReference="69" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 56 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX57" valueReference="70" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 57 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX58" valueReference="71" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 58 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX59" valueReference="72" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 59 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX60" valueReference="73" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 60 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX61" valueReference="74" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 61 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX62" valueReference="75" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 62 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX63" valueReference="76" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 63 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX64" valueReference="77" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 64 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX65" valueReference="78" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 65 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX66" valueReference="79" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 66 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX67" valueReference="80" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 67 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX68" valueReference="81" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 68 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX69" valueReference="82" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 69 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX70" valueReference="83" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 70 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX71" valueReference="84" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 71 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX72" valueReference="85" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 72 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX73" valueReference="86" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 73 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX74" valueReference="87" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 74 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX75" valueReference="88" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 75 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX76" valueReference="89" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 76 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX77" valueReference="90" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 77 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX78" valueReference="91" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 78 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX79" valueReference="92" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 79 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX80" valueReference="93" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 80 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX81" valueReference="94" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 81 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX82" valueReference="95" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 82 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX83" valueReference="96" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 83 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX84" valueReference="97" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 84 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX85" valueReference="98" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 85 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX86" valueReference="99" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 86 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX87" valueReference="100" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 87 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX88" valueReference="101" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 88 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX89" valueReference="102" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 89 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX90" valueReference="103" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 90 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX91" valueReference="104" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 91 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX92" valueReference="105" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 92 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX93" valueReference="106" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 93 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX94" valueReference="107" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 94 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX95" valueReference="108" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 95 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX96" valueReference="109" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 96 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX97" valueReference="110" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 97 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX98" valueReference="111" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 98 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX99" valueReference="112" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 99 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX100" valueReference="113" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 100 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX101" valueReference="114" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 101 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX102" valueReference="115" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 102 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX103" valueReference="116" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 103 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX104" valueReference="117" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 104 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX105" valueReference="118" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 105 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX106" valueReference="119" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 106 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX107" valueReference="120" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 107 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX108" valueReference="121" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 108 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX109" valueReference="122" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 109 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX110" valueReference="123" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 110 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX111" valueReference="124" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 111 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX112" valueReference="125" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 112 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX113" valueReference="126" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 113 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX114" valueReference="127" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 114 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX115" valueReference="128" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 115 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX116" valueReference="129" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 116 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX117" valueReference="130" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 117 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX118" valueReference="131" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 118 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX119" valueReference="132" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 119 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX120" valueReference="133" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 120 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX121" valueReference="134" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 121 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX122" valueReference="135" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 122 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX123" valueReference="136" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 123 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX124" valueReference="137" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 124 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX125" valueReference="138" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 125 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX126" valueReference="139" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 126 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX127" valueReference="140" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 127 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX128" valueReference="141" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 128 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX129" valueReference="142" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 129 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX130" valueReference="143" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 130 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX131" valueReference="144" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 131 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX132" valueReference="145" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 132 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX133" valueReference="146" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 133 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX134" valueReference="147" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 134 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX135" valueReference="148" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 135 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX136" valueReference="149" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 136 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX137" valueReference="150" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 137 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX138" valueReference="151" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 138 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX139" valueReference="152" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 139 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX140" valueReference="153" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 140 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX141" valueReference="154" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 141 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX142" valueReference="155" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 142 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX143" valueReference="156" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 143 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX144" valueReference="157" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 144 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX145" valueReference="158" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 145 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX146" valueReference="159" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 146 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX147" valueReference="160" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 147 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX148" valueReference="161" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 148 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX149" valueReference="162" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 149 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX150" valueReference="163" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 150 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX151" valueReference="164" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 151 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX152" valueReference="165" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 152 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX153" valueReference="166" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 153 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX154" valueReference="167" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 154 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX155" valueReference="168" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 155 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX156" valueReference="169" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 156 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX157" valueReference="170" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 157 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX158" valueReference="171" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 158 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX159" valueReference="172" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 159 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX160" valueReference="173" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 160 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX161" valueReference="174" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 161 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX162" valueReference="175" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 162 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX163" valueReference="176" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 163 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX164" valueReference="177" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 164 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX165" valueReference="178" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 165 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX166" valueReference="179" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 166 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX167" valueReference="180" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 167 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX168" valueReference="181" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 168 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX169" valueReference="182" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 169 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX170" valueReference="183" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 170 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX171" valueReference="184" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 171 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX172" valueReference="185" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 172 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX173" valueReference="186" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 173 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX174" valueReference="187" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 174 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX175" valueReference="188" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 175 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX176" valueReference="189" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 176 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX177" valueReference="190" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 177 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX178" valueReference="191" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 178 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX179" valueReference="192" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 179 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX180" valueReference="193" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 180 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX181" valueReference="194" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 181 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX182" valueReference="195" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 182 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX183" valueReference="196" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 183 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX184" valueReference="197" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 184 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX185" valueReference="198" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 185 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX186" valueReference="199" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 186 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX187" valueReference="200" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 187 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX188" valueReference="201" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 188 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX189" valueReference="202" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 189 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX190" valueReference="203" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 190 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX191" valueReference="204" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 191 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX192" valueReference="205" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 192 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX193" valueReference="206" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 193 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX194" valueReference="207" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 194 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX195" valueReference="208" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 195 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX196" valueReference="209" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 196 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX197" valueReference="210" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 197 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX198" valueReference="211" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 198 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX199" valueReference="212" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 199 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewX200" valueReference="213" causality="output" variability="continuous" initial="calculated" description="Preview: position x at t + 200 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY1" valueReference="214" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 1 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY2" valueReference="215" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 2 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY3" valueReference="216" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 3 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY4" valueReference="217" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 4 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY5" valueReference="218" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 5 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY6" valueReference="219" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 6 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY7" valueReference="220" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 7 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY8" valueReference="221" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 8 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY9" valueReference="222" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 9 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY10" valueReference="223" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 10 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY11" valueReference="224" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 11 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY12" valueReference="225" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 12 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY13" valueReference="226" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 13 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY14" valueReference="227" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 14 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY15" valueReference="228" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 15 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY16" valueReference="229" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 16 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY17" valueReference="230" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 17 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY18" valueReference="231" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 18 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY19" valueReference="232" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 19 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY20" valueReference="233" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 20 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY21" valueReference="234" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 21 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY22" valueReference="235" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 22 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY23" valueReference="236" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 23 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY24" valueReference="237" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 24 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY25" valueReference="238" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 25 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY26" valueReference="239" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 26 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY27" valueReference="240" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 27 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY28" valueReference="241" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 28 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY29" valueReference="242" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 29 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY30" valueReference="243" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 30 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY31" valueReference="244" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 31 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY32" valueReference="245" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 32 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY33" valueReference="246" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 33 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY34" valueReference="247" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 34 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY35" valueReference="248" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 35 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY36" valueReference="249" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 36 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY37" valueReference="250" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 37 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY38" valueReference="251" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 38 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY39" valueReference="252" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 39 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY40" valueReference="253" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 40 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY41" valueReference="254" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 41 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY42" valueReference="255" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 42 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY43" valueReference="256" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 43 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY44" valueReference="257" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 44 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY45" valueReference="258" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 45 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY46" valueReference="259" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 46 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY47" valueReference="260" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 47 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY48" valueReference="261" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 48 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY49" valueReference="262" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 49 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY50" valueReference="263" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 50 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY51" valueReference="264" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 51 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY52" valueReference="265" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 52 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY53" valueReference="266" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 53 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY54" valueReference="267" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 54 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY55" valueReference="268" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 55 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY56" valueReference="269" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 56 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY57" valueReference="270" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 57 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY58" valueReference="271" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 58 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY59" valueReference="272" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 59 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY60" valueReference="273" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 60 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY61" valueReference="274" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 61 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY62" valueReference="275" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 62 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY63" valueReference="276" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 63 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY64" valueReference="277" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 64 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY65" valueReference="278" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 65 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY66" valueReference="279" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 66 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY67" valueReference="280" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 67 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY68" valueReference="281" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 68 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY69" valueReference="282" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 69 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY70" valueReference="283" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 70 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY71" valueReference="284" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 71 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY72" valueReference="285" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 72 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY73" valueReference="286" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 73 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY74" valueReference="287" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 74 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY75" valueReference="288" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 75 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY76" valueReference="289" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 76 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY77" valueReference="290" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 77 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY78" valueReference="291" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 78 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY79" valueReference="292" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 79 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY80" valueReference="293" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 80 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY81" valueReference="294" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 81 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY82" valueReference="295" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 82 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY83" valueReference="296" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 83 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY84" valueReference="297" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 84 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY85" valueReference="298" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 85 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY86" valueReference="299" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 86 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY87" valueReference="300" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 87 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY88" valueReference="301" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 88 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY89" valueReference="302" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 89 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY90" valueReference="303" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 90 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY91" valueReference="304" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 91 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY92" valueReference="305" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 92 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY93" valueReference="306" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 93 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY94" valueReference="307" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 94 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY95" valueReference="308" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 95 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY96" valueReference="309" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 96 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY97" valueReference="310" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 97 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY98" valueReference="311" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 98 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY99" valueReference="312" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 99 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY100" valueReference="313" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 100 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY101" valueReference="314" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 101 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY102" valueReference="315" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 102 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY103" valueReference="316" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 103 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY104" valueReference="317" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 104 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY105" valueReference="318" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 105 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY106" valueReference="319" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 106 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY107" valueReference="320" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 107 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY108" valueReference="321" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 108 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY109" valueReference="322" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 109 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY110" valueReference="323" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 110 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY111" valueReference="324" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 111 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY112" valueReference="325" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 112 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY113" valueReference="326" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 113 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY114" valueReference="327" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 114 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY115" valueReference="328" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 115 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY116" valueReference="329" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 116 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY117" valueReference="330" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 117 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY118" valueReference="331" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 118 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY119" valueReference="332" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 119 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY120" valueReference="333" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 120 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY121" valueReference="334" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 121 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY122" valueReference="335" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 122 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY123" valueReference="336" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 123 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY124" valueReference="337" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 124 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY125" valueReference="338" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 125 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY126" valueReference="339" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 126 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY127" valueReference="340" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 127 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY128" valueReference="341" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 128 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY129" valueReference="342" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 129 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY130" valueReference="343" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 130 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY131" valueReference="344" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 131 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY132" valueReference="345" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 132 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY133" valueReference="346" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 133 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY134" valueReference="347" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 134 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY135" valueReference="348" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 135 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY136" valueReference="349" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 136 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY137" valueReference="350" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 137 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY138" valueReference="351" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 138 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY139" valueReference="352" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 139 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY140" valueReference="353" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 140 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY141" valueReference="354" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 141 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY142" valueReference="355" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 142 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY143" valueReference="356" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 143 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY144" valueReference="357" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 144 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY145" valueReference="358" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 145 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY146" valueReference="359" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 146 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY147" valueReference="360" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 147 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY148" valueReference="361" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 148 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY149" valueReference="362" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 149 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY150" valueReference="363" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 150 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY151" valueReference="364" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 151 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY152" valueReference="365" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 152 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY153" valueReference="366" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 153 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY154" valueReference="367" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 154 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY155" valueReference="368" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 155 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY156" valueReference="369" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 156 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY157" valueReference="370" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 157 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY158" valueReference="371" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 158 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY159" valueReference="372" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 159 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY160" valueReference="373" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 160 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY161" valueReference="374" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 161 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY162" valueReference="375" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 162 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY163" valueReference="376" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 163 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY164" valueReference="377" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 164 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY165" valueReference="378" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 165 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY166" valueReference="379" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 166 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY167" valueReference="380" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 167 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY168" valueReference="381" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 168 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY169" valueReference="382" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 169 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY170" valueReference="383" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 170 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY171" valueReference="384" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 171 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY172" valueReference="385" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 172 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY173" valueReference="386" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 173 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY174" valueReference="387" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 174 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY175" valueReference="388" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 175 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY176" valueReference="389" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 176 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY177" valueReference="390" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 177 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY178" valueReference="391" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 178 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY179" valueReference="392" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 179 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY180" valueReference="393" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 180 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY181" valueReference="394" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 181 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY182" valueReference="395" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 182 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY183" valueReference="396" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 183 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY184" valueReference="397" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 184 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY185" valueReference="398" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 185 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY186" valueReference="399" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 186 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY187" valueReference="400" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 187 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY188" valueReference="401" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 188 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY189" valueReference="402" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 189 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY190" valueReference="403" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 190 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY191" valueReference="404" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 191 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY192" valueReference="405" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 192 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY193" valueReference="406" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 193 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY194" valueReference="407" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 194 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY195" valueReference="408" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 195 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY196" valueReference="409" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 196 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY197" valueReference="410" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 197 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY198" valueReference="411" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 198 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY199" valueReference="412" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 199 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewY200" valueReference="413" causality="output" variability="continuous" initial="calculated" description="Preview: position y at t + 200 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ1" valueReference="414" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 1 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ2" valueReference="415" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 2 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ3" valueReference="416" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 3 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ4" valueReference="417" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 4 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ5" valueReference="418" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 5 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ6" valueReference="419" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 6 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ7" valueReference="420" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 7 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ8" valueReference="421" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 8 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ9" valueReference="422" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 9 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ10" valueReference="423" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 10 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ11" valueReference="424" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 11 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ12" valueReference="425" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 12 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ13" valueReference="426" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 13 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ14" valueReference="427" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 14 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ15" valueReference="428" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 15 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ16" valueReference="429" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 16 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ17" valueReference="430" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 17 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ18" valueReference="431" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 18 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ19" valueReference="432" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 19 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ20" valueReference="433" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 20 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ21" valueReference="434" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 21 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ22" valueReference="435" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 22 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ23" valueReference="436" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 23 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ24" valueReference="437" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 24 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ25" valueReference="438" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 25 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ26" valueReference="439" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 26 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ27" valueReference="440" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 27 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ28" valueReference="441" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 28 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ29" valueReference="442" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 29 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ30" valueReference="443" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 30 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ31" valueReference="444" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 31 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ32" valueReference="445" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 32 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ33" valueReference="446" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 33 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ34" valueReference="447" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 34 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ35" valueReference="448" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 35 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ36" valueReference="449" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 36 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ37" valueReference="450" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 37 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ38" valueReference="451" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 38 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ39" valueReference="452" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 39 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ40" valueReference="453" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 40 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ41" valueReference="454" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 41 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ42" valueReference="455" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 42 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ43" valueReference="456" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 43 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ44" valueReference="457" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 44 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ45" valueReference="458" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 45 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ46" valueReference="459" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 46 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ47" valueReference="460" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 47 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ48" valueReference="461" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 48 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ49" valueReference="462" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 49 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ50" valueReference="463" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 50 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ51" valueReference="464" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 51 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ52" valueReference="465" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 52 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ53" valueReference="466" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 53 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ54" valueReference="467" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 54 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ55" valueReference="468" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 55 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ56" valueReference="469" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 56 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ57" valueReference="470" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 57 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ58" valueReference="471" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 58 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ59" valueReference="472" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 59 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ60" valueReference="473" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 60 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ61" valueReference="474" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 61 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ62" valueReference="475" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 62 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ63" valueReference="476" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 63 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ64" valueReference="477" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 64 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ65" valueReference="478" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 65 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ66" valueReference="479" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 66 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ67" valueReference="480" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 67 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ68" valueReference="481" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 68 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ69" valueReference="482" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 69 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ70" valueReference="483" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 70 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ71" valueReference="484" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 71 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ72" valueReference="485" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 72 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ73" valueReference="486" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 73 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ74" valueReference="487" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 74 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ75" valueReference="488" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 75 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ76" valueReference="489" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 76 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ77" valueReference="490" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 77 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ78" valueReference="491" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 78 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ79" valueReference="492" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 79 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ80" valueReference="493" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 80 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ81" valueReference="494" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 81 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ82" valueReference="495" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 82 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ83" valueReference="496" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 83 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ84" valueReference="497" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 84 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ85" valueReference="498" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 85 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ86" valueReference="499" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 86 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ87" valueReference="500" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 87 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ88" valueReference="501" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 88 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ89" valueReference="502" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 89 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ90" valueReference="503" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 90 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ91" valueReference="504" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 91 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ92" valueReference="505" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 92 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ93" valueReference="506" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 93 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ94" valueReference="507" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 94 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ95" valueReference="508" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 95 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ96" valueReference="509" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 96 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ97" valueReference="510" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 97 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ98" valueReference="511" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 98 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ99" valueReference="512" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 99 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ100" valueReference="513" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 100 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ101" valueReference="514" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 101 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ102" valueReference="515" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 102 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ103" valueReference="516" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 103 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ104" valueReference="517" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 104 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ105" valueReference="518" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 105 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ106" valueReference="519" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 106 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ107" valueReference="520" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 107 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ108" valueReference="521" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 108 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ109" valueReference="522" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 109 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ110" valueReference="523" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 110 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ111" valueReference="524" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 111 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ112" valueReference="525" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 112 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ113" valueReference="526" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 113 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ114" valueReference="527" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 114 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ115" valueReference="528" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 115 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ116" valueReference="529" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 116 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ117" valueReference="530" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 117 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ118" valueReference="531" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 118 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ119" valueReference="532" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 119 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ120" valueReference="533" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 120 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ121" valueReference="534" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 121 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ122" valueReference="535" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 122 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ123" valueReference="536" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 123 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ124" valueReference="537" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 124 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ125" valueReference="538" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 125 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ126" valueReference="539" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 126 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ127" valueReference="540" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 127 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ128" valueReference="541" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 128 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ129" valueReference="542" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 129 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ130" valueReference="543" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 130 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ131" valueReference="544" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 131 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ132" valueReference="545" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 132 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ133" valueReference="546" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 133 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ134" valueReference="547" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 134 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ135" valueReference="548" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 135 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ136" valueReference="549" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 136 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ137" valueReference="550" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 137 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ138" valueReference="551" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 138 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ139" valueReference="552" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 139 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ140" valueReference="553" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 140 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ141" valueReference="554" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 141 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ142" valueReference="555" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 142 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ143" valueReference="556" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 143 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ144" valueReference="557" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 144 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ145" valueReference="558" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 145 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ146" valueReference="559" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 146 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ147" valueReference="560" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 147 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ148" valueReference="561" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 148 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ149" valueReference="562" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 149 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ150" valueReference="563" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 150 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ151" valueReference="564" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 151 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ152" valueReference="565" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 152 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ153" valueReference="566" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 153 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ154" valueReference="567" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 154 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ155" valueReference="568" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 155 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ156" valueReference="569" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 156 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ157" valueReference="570" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 157 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ158" valueReference="571" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 158 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ159" valueReference="572" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 159 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ160" valueReference="573" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 160 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ161" valueReference="574" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 161 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ162" valueReference="575" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 162 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ163" valueReference="576" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 163 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ164" valueReference="577" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 164 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ165" valueReference="578" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 165 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ166" valueReference="579" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 166 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ167" valueReference="580" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 167 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ168" valueReference="581" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 168 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ169" valueReference="582" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 169 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ170" valueReference="583" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 170 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ171" valueReference="584" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 171 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ172" valueReference="585" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 172 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ173" valueReference="586" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 173 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ174" valueReference="587" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 174 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ175" valueReference="588" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 175 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ176" valueReference="589" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 176 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ177" valueReference="590" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 177 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ178" valueReference="591" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 178 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ179" valueReference="592" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 179 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ180" valueReference="593" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 180 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ181" valueReference="594" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 181 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ182" valueReference="595" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 182 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ183" valueReference="596" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 183 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ184" valueReference="597" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 184 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ185" valueReference="598" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 185 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ186" valueReference="599" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 186 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ187" valueReference="600" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 187 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ188" valueReference="601" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 188 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ189" valueReference="602" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 189 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ190" valueReference="603" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 190 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ191" valueReference="604" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 191 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ192" valueReference="605" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 192 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ193" valueReference="606" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 193 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ194" valueReference="607" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 194 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ195" valueReference="608" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 195 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ196" valueReference="609" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 196 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ197" valueReference="610" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 197 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ198" valueReference="611" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 198 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ199" valueReference="612" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 199 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="previewZ200" valueReference="613" causality="output" variability="continuous" initial="calculated" description="Preview: position z at t + 200 previewStep, the noise-free truth (previewMeasured false) or the measured position (true); 0 beyond previewLength">
      <Real unit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="heartRate" valueReference="614" causality="parameter" variability="fixed" initial="exact" description="Mean heart rate (120 bpm in section 2.2)">
      <Real unit="bpm" start="120" min="20" max="300"/>
    </ScalarVariable>
    <ScalarVariable name="heartRateStd" valueReference="615" causality="parameter" variability="fixed" initial="exact" description="Standard deviation of the heart rate (RR process of ECGSYN)">
      <Real unit="bpm" start="1.5" min="0" max="30"/>
    </ScalarVariable>
    <ScalarVariable name="respirationRate" valueReference="616" causality="parameter" variability="fixed" initial="exact" description="Respiration rate: breathing motion, respiratory sinus arrhythmia, ECG baseline wander (0.37 Hz in section 2.2)">
      <Real unit="Hz" start="0.37" min="0.05" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="lfHfRatio" valueReference="617" causality="parameter" variability="fixed" initial="exact" description="LF/HF power ratio of the RR process (Mayer waves at 0.1 Hz against respiratory sinus arrhythmia)">
      <Real unit="1" start="0.5" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="electromechanicalDelay" valueReference="618" causality="parameter" variability="fixed" initial="exact" description="Delay of the mechanical contraction after the R wave (150-200 ms, section 4.2)">
      <Real unit="s" start="0.175" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="breathingRms" valueReference="619" causality="parameter" variability="fixed" initial="exact" description="3-D RMS of the breathing component (2.86 mm in section 2.2)">
      <Real unit="mm" start="2.86" min="0" max="50"/>
    </ScalarVariable>
    <ScalarVariable name="heartbeatRms" valueReference="620" causality="parameter" variability="fixed" initial="exact" description="3-D RMS of the heartbeat component (4.18 mm in section 2.2)">
      <Real unit="mm" start="4.18" min="0" max="50"/>
    </ScalarVariable>
    <ScalarVariable name="amplitudeModulation" valueReference="621" causality="parameter" variability="fixed" initial="exact" description="Heartbeat amplitude modulation by lung volume: 1 + m (v - 1/2)">
      <Real unit="1" start="0.2" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="noiseStd" valueReference="622" causality="parameter" variability="fixed" initial="exact" description="Measurement noise per axis (standard deviation); 0.17 mm leaves 0.27 mm RMS above 26 Hz at 257 Hz, as in section 2.2">
      <Real unit="mm" start="0.17" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="outlierRate" valueReference="623" causality="parameter" variability="fixed" initial="exact" description="Sonomicrometer outliers (echoes) per second: single samples off by outlierMagnitude in a random direction. The thesis's data had such jumps but no count is given; 0.1 puts about six into 56 s">
      <Real unit="1/s" start="0.1" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="outlierMagnitude" valueReference="624" causality="parameter" variability="fixed" initial="exact" description="Size of an outlier jump (the dissertation mentions 5 mm jumps)">
      <Real unit="mm" start="5" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="ectopicRate" valueReference="625" causality="parameter" variability="fixed" initial="exact" description="Probability of a beat being a premature ventricular beat">
      <Real unit="1" start="0" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="sampleRate" valueReference="626" causality="parameter" variability="fixed" initial="exact" description="Sample rate of the underlying data: 256.9375 Hz, which 8x interpolation takes to the 2055.5 Hz of Table 5.4 (section 2.2 rounds it to 257 Hz, Table 5.3 to 256.9); a replayed record uses its own">
      <Real unit="Hz" start="256.9375" min="10" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="previewStep" valueReference="627" causality="parameter" variability="fixed" initial="exact" description="Spacing of the preview samples (the controller period, 0.5 ms)">
      <Real unit="s" start="0.0005" min="1e-05" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="Seed of every random part">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="interpolation" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Delivery between data samples: 0 hold, 1 linear, 2 cubic (Catmull-Rom), 3 extrapolate (the line through the two latest samples; causal like hold, where linear reads one sample ahead and cubic two)">
      <Integer start="2" min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="previewLength" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Number of preview samples computed (up to 200)">
      <Integer start="0" min="0" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="replayFile" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="Empty: synthetic. Otherwise a CSV (time,x,y,z[,ecg]) or a WFDB header (.hea) whose channel is replayed and whose .atr beats drive the motion; absolute, or relative to the FMU resources or the working directory">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="ecgChannel" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="WFDB replay: the ECG channel, by index or description (e.g. MLII)">
      <String start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ectopicTimes" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Times (s, comma-separated) of premature ventricular beats">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="beatIndex" valueReference="3" causality="output" variability="discrete" initial="calculated" description="Ground truth: beats since the start time (-1 before the first)">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="ectopic" valueReference="0" causality="output" variability="discrete" initial="calculated" description="Ground truth: the current beat is a premature ventricular beat">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="playbackRate" valueReference="628" causality="parameter" variability="fixed" initial="exact" description="Data seconds per simulated second (1: in real time). 2000/2055.5 plays data resampled to 2055.5 Hz one sample per 0.5 ms tick, the reading of Table 5.4 that slows heart and breathing by 2.7 %">
      <Real unit="1" start="1" min="0.01" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="ecgFaults" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="ECG faults for safety tests, comma-separated START:END:flat (lead off: 0 mV) or START:END:noise[:STD] (white noise only, STD mV, default 0.1), in data seconds; the motion is untouched">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="previewMeasured" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="What the preview shows: false, the noise-free truth (breathing + heartbeat); true, the measured position (positionX..Z: noise and outliers included), the future of the data the loop is given, the thesis's exact reference (5.2)">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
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
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies=""/>
      <Unknown index="464" dependencies=""/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies=""/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies=""/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies=""/>
      <Unknown index="499" dependencies=""/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies=""/>
      <Unknown index="504" dependencies=""/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies=""/>
      <Unknown index="529" dependencies=""/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="532" dependencies=""/>
      <Unknown index="533" dependencies=""/>
      <Unknown index="534" dependencies=""/>
      <Unknown index="535" dependencies=""/>
      <Unknown index="536" dependencies=""/>
      <Unknown index="537" dependencies=""/>
      <Unknown index="538" dependencies=""/>
      <Unknown index="539" dependencies=""/>
      <Unknown index="540" dependencies=""/>
      <Unknown index="541" dependencies=""/>
      <Unknown index="542" dependencies=""/>
      <Unknown index="543" dependencies=""/>
      <Unknown index="544" dependencies=""/>
      <Unknown index="545" dependencies=""/>
      <Unknown index="546" dependencies=""/>
      <Unknown index="547" dependencies=""/>
      <Unknown index="548" dependencies=""/>
      <Unknown index="549" dependencies=""/>
      <Unknown index="550" dependencies=""/>
      <Unknown index="551" dependencies=""/>
      <Unknown index="552" dependencies=""/>
      <Unknown index="553" dependencies=""/>
      <Unknown index="554" dependencies=""/>
      <Unknown index="555" dependencies=""/>
      <Unknown index="556" dependencies=""/>
      <Unknown index="557" dependencies=""/>
      <Unknown index="558" dependencies=""/>
      <Unknown index="559" dependencies=""/>
      <Unknown index="560" dependencies=""/>
      <Unknown index="561" dependencies=""/>
      <Unknown index="562" dependencies=""/>
      <Unknown index="563" dependencies=""/>
      <Unknown index="564" dependencies=""/>
      <Unknown index="565" dependencies=""/>
      <Unknown index="566" dependencies=""/>
      <Unknown index="567" dependencies=""/>
      <Unknown index="568" dependencies=""/>
      <Unknown index="569" dependencies=""/>
      <Unknown index="570" dependencies=""/>
      <Unknown index="571" dependencies=""/>
      <Unknown index="572" dependencies=""/>
      <Unknown index="573" dependencies=""/>
      <Unknown index="574" dependencies=""/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies=""/>
      <Unknown index="579" dependencies=""/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="581" dependencies=""/>
      <Unknown index="582" dependencies=""/>
      <Unknown index="583" dependencies=""/>
      <Unknown index="584" dependencies=""/>
      <Unknown index="585" dependencies=""/>
      <Unknown index="586" dependencies=""/>
      <Unknown index="587" dependencies=""/>
      <Unknown index="588" dependencies=""/>
      <Unknown index="589" dependencies=""/>
      <Unknown index="590" dependencies=""/>
      <Unknown index="591" dependencies=""/>
      <Unknown index="592" dependencies=""/>
      <Unknown index="593" dependencies=""/>
      <Unknown index="594" dependencies=""/>
      <Unknown index="595" dependencies=""/>
      <Unknown index="596" dependencies=""/>
      <Unknown index="597" dependencies=""/>
      <Unknown index="598" dependencies=""/>
      <Unknown index="599" dependencies=""/>
      <Unknown index="600" dependencies=""/>
      <Unknown index="601" dependencies=""/>
      <Unknown index="602" dependencies=""/>
      <Unknown index="603" dependencies=""/>
      <Unknown index="604" dependencies=""/>
      <Unknown index="605" dependencies=""/>
      <Unknown index="606" dependencies=""/>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies=""/>
      <Unknown index="614" dependencies=""/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="636" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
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
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
