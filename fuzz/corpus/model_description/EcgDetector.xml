<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="EcgDetector"
  guid="{9993cac3-9a48-49d5-b311-ee4b8afa7cce}"
  description="Real-time (causal) detection of the ECG's QRS complexes, T and P waves on the dyadic wavelet transform (after Bahoura et al. 1997, Bebek 2008 section 4.3), with the cardiac-cycle model of Fig 4.7 / Fig 3.2 (irregularity flag, confidence) and the heart period from each wave type (section 4.4). Every decision uses past samples only, within a declared latency: 0.4 s for QRS, 0.45 s for T, 0.7 s for P."
  author="armc-fmi"
  version="0.1.0"
  generationTool="armc-fmi packager"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="EcgDetector"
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
    <Unit name="mV"><BaseUnit kg="1" m="2" s="-3" A="-1" factor="0.001"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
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
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.0038910505836575876"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="ecg" valueReference="0" causality="input" variability="continuous" description="The ECG (one lead, MLII-like), sampled by the detector at sampleRate: each sample n at t = n / sampleRate inside a communication step takes the input value held over that step">
      <Real unit="mV" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="sampleRate" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Rate at which the input is sampled (Hz); the detector resamples it causally (linear interpolation) to its working rate of 250 Hz">
      <Real unit="Hz" start="257" min="250" max="2000"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="qrsThreshold" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="QRS threshold between the running noise-peak (0) and signal-peak (1) levels of the feature W_2^2^2 + 2 W_2^3^2 integrated over 110 ms (Pan-Tompkins 1985 rule)">
      <Real unit="1" start="0.12" min="0.01" max="0.9"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="adaptation" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="Weight of each new peak in the running signal- and noise-peak levels (adaptive thresholds)">
      <Real unit="1" start="0.3" min="0.001" max="1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="refractoryPeriod" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="No second QRS within this time of a QRS">
      <Real unit="s" start="0.22" min="0.1" max="0.35"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="learningTime" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="The first seconds set the peak levels; at their end their largest QRS is reported if its R peak is still within the QRS latency">
      <Real unit="s" start="0.6" min="0.2" max="10"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="tThreshold" valueReference="6" causality="parameter" variability="fixed" initial="exact" description="A T wave counts if its W_2^4 modulus-maxima pair is at least this fraction of the QRS pair at 2^4">
      <Real unit="1" start="0.01" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="pThreshold" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="A P wave counts if its W_2^4 modulus-maxima pair is at least this fraction of the QRS pair at 2^4">
      <Real unit="1" start="0.015" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="prTolerance" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="After the first beat a P counts only if its PR interval (P peak to R peak) is within this of the median of the last three beats">
      <Real unit="s" start="0.05" min="0.005" max="0.3"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="rrTolerance" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="Cycle model: an RR interval is regular within this fraction of the running mean RR">
      <Real unit="1" start="0.2" min="0.01" max="1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="overdueFactor" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Cycle model: a QRS is overdue (a missed beat) this many mean RR intervals after the last one">
      <Real unit="1" start="1.5" min="1.05" max="5"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="confidenceRate" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Cycle model: weight of each closed cycle (1 regular, 0 not) in the confidence average">
      <Real unit="1" start="0.25" min="0.01" max="1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="periodMin" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Period estimates shorter than this are discarded (section 4.4 period bounds)">
      <Real unit="s" start="0.25" min="0.1" max="5"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="periodMax" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="Period estimates longer than this are discarded (section 4.4 period bounds)">
      <Real unit="s" start="2" min="0.1" max="5"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="rPeakTime" valueReference="14" causality="output" variability="discrete" initial="calculated" description="Where the R peak of the latest QRS is (s of the input signal; -1 before the first)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="tPeakTime" valueReference="15" causality="output" variability="discrete" initial="calculated" description="Where the peak of the latest T wave is (s of the input signal; -1 before the first)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="pPeakTime" valueReference="16" causality="output" variability="discrete" initial="calculated" description="Where the peak of the latest P wave is (s of the input signal; -1 before the first)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="rDecisionTime" valueReference="17" causality="output" variability="discrete" initial="calculated" description="When the latest QRS was decided: the time of the input sample that decided it (-1 before the first)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="tDecisionTime" valueReference="18" causality="output" variability="discrete" initial="calculated" description="When the latest T wave was decided: the time of the input sample that decided it (-1 before the first)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="pDecisionTime" valueReference="19" causality="output" variability="discrete" initial="calculated" description="When the latest P wave was decided: the time of the input sample that decided it (-1 before the first)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="rrPeriod" valueReference="20" causality="output" variability="discrete" initial="calculated" description="Heart period from successive QRS, divided by the cycles spanned (section 4.4; -1 while unknown)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="ttPeriod" valueReference="21" causality="output" variability="discrete" initial="calculated" description="Heart period from successive T waves, a missed one counted as two cycles (section 4.4; -1 while unknown)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="ppPeriod" valueReference="22" causality="output" variability="discrete" initial="calculated" description="Heart period from successive P waves, a missed one counted as two cycles (section 4.4; -1 while unknown)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="heartPeriod" valueReference="23" causality="output" variability="discrete" initial="calculated" description="Heart period: the mean of the known rrPeriod, ttPeriod and ppPeriod (section 4.4; -1 while none is known)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="confidence" valueReference="24" causality="output" variability="discrete" initial="calculated" description="Confidence in [0, 1]: the cycle model's running share of regular cycles, decaying with time constant one RR once a QRS is overdue (section 3.2 safety switch), times the signal quality, which falls from 1 to 0 as the noise ratio rises from 0.07 to 0.3">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="qrsCount" valueReference="0" causality="output" variability="discrete" initial="calculated" description="QRS complexes detected so far">
      <Integer/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="tCount" valueReference="1" causality="output" variability="discrete" initial="calculated" description="T waves detected so far">
      <Integer/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="pCount" valueReference="2" causality="output" variability="discrete" initial="calculated" description="P waves detected so far">
      <Integer/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="cycleState" valueReference="3" causality="output" variability="discrete" initial="calculated" description="Cardiac-cycle model state (Fig 4.7 / Fig 3.2): 0 learning, 1 systole after QRS (A, B), 2 diastole after T (C, D), 3 atrial systole after P (E), 4 irregular (F)">
      <Integer/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="irregularEvents" valueReference="4" causality="output" variability="discrete" initial="calculated" description="Times the cycle model entered the irregular state (out-of-sequence, missed or overdue waves)">
      <Integer/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="qrsPulse" valueReference="0" causality="output" variability="discrete" initial="calculated" description="True for the communication step in which a QRS was decided">
      <Boolean/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="tPulse" valueReference="1" causality="output" variability="discrete" initial="calculated" description="True for the communication step in which a T wave was decided">
      <Boolean/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="pPulse" valueReference="2" causality="output" variability="discrete" initial="calculated" description="True for the communication step in which a P wave was decided">
      <Boolean/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="irregular" valueReference="3" causality="output" variability="discrete" initial="calculated" description="The cycle model is in its irregular state (F): switch the feedforward off">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="noiseGain" valueReference="25" causality="parameter" variability="fixed" initial="exact" description="In noise the QRS threshold's fraction rises by this times the noise ratio (noise over signal peak level) above 0.07. Off by default: on synthesised muscle and electrode noise at 12 and 6 dB added to MIT-BIH 101, 106, 112, 115 and 122, 1 halves the false detections at 6 dB but misses more beats, and on MIT-BIH DS1 it costs beats in records with real noise (5-fold held-out DER 0.33 % at 0, 0.34 % searched over 0, 0.5 and 1)">
      <Real unit="1" start="0" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="ecg2" valueReference="26" causality="input" variability="continuous" description="A second ECG lead (mV), read only with leads = 2: its own QRS detector runs beside the first lead's, and the beats come from the second lead while the first lead's signal quality is at least 0.4 below its own or the first lead has decided no QRS for 1.66 mean R-R intervals (a beat within 0.1 s of a reported one is the same beat); T and P stay the first lead's">
      <Real unit="mV" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="leads" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="ECG leads the detector reads: 1 (ecg) or 2 (ecg and ecg2)">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="noiseTReach" valueReference="27" causality="parameter" variability="fixed" initial="exact" description="In noise the T window (where a peak flatter than the last QRS is taken for a T wave) reaches further into the R-R interval: at zero signal quality to this fraction of the mean RR, at full quality the fixed window (0: off)">
      <Real unit="1" start="0.9" min="0" max="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
