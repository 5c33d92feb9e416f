<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="WhiskerSensor"
  guid="{5d0c3c7e-9b2e-4f5e-8d7a-6a1f4c2b9e31}"
  description="The 3-D whisker contact position sensor of Bebek (2008) chapter 6, both designs: heart and tool positions in; strains, bridge voltages, the calibrated tip position, its covariance (C.9) and an out-of-range flag out. Flexure mechanics (6.4-6.32), half bridges (6.1-6.3), amplifier, 12-bit DAQ, linear transducer, calibration fits (Figs 6.17, 6.22), lateral resonance, optional hysteresis, seeded noise."
  author="armc-fmi"
  version="0.1.0"
  generationTool="armc-fmi packager"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="WhiskerSensor"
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
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="Ohm"><BaseUnit kg="1" m="2" s="-3" A="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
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
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.0005"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="heartPositionX" valueReference="0" causality="input" variability="continuous" description="Heart point-of-interest position, X (the whisker's tip touches it)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="heartPositionY" valueReference="1" causality="input" variability="continuous" description="Heart point-of-interest position, Y (the whisker's tip touches it)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="heartPositionZ" valueReference="2" causality="input" variability="continuous" description="Heart point-of-interest position, Z (the whisker's tip touches it)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="toolPositionX" valueReference="3" causality="input" variability="continuous" description="Tool tip (sensor base) position, X, in the heart's frame">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="toolPositionY" valueReference="4" causality="input" variability="continuous" description="Tool tip (sensor base) position, Y, in the heart's frame">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="toolPositionZ" valueReference="5" causality="input" variability="continuous" description="Tool tip (sensor base) position, Z, in the heart's frame">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="strainX" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Measured strain of the x flexure, eps_x (raw sensory data theta_1)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="strainY" valueReference="7" causality="output" variability="continuous" initial="calculated" description="Measured strain of the y flexure, eps_y (theta_2)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="transducerZ" valueReference="8" causality="output" variability="continuous" initial="calculated" description="Measured linear transducer extension d_z (theta_3), to its resolution">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="bridgeVoltageX" valueReference="9" causality="output" variability="continuous" initial="calculated" description="x half-bridge output V_O as converted (before amplification; eq. 6.1)">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="bridgeVoltageY" valueReference="10" causality="output" variability="continuous" initial="calculated" description="y half-bridge output V_O as converted (before amplification; eq. 6.1)">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="positionX" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Reported tip position relative to the sensor base at rest, X: strain to position by eq. 6.18 (design 1) or 6.29-6.32 (design 2), then the inverse of the calibration fit (Fig 6.17 / 6.22)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="positionY" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Reported tip position relative to the sensor base at rest, Y: strain to position by eq. 6.18 (design 1) or 6.29-6.32 (design 2), then the inverse of the calibration fit (Fig 6.17 / 6.22)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="positionZ" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Reported tip position relative to the sensor base at rest, Z: strain to position by eq. 6.18 (design 1) or 6.29-6.32 (design 2), then the inverse of the calibration fit (Fig 6.17 / 6.22)">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="covarianceXX" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Covariance J Q J^T of the reported position (Appendix C, eq. C.9), element XX; Q from the noise and quantisation of theta">
      <Real unit="mm2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="covarianceXY" valueReference="15" causality="output" variability="continuous" initial="calculated" description="Covariance J Q J^T of the reported position (Appendix C, eq. C.9), element XY; Q from the noise and quantisation of theta">
      <Real unit="mm2"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="covarianceXZ" valueReference="16" causality="output" variability="continuous" initial="calculated" description="Covariance J Q J^T of the reported position (Appendix C, eq. C.9), element XZ; Q from the noise and quantisation of theta">
      <Real unit="mm2"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="covarianceYY" valueReference="17" causality="output" variability="continuous" initial="calculated" description="Covariance J Q J^T of the reported position (Appendix C, eq. C.9), element YY; Q from the noise and quantisation of theta">
      <Real unit="mm2"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="covarianceYZ" valueReference="18" causality="output" variability="continuous" initial="calculated" description="Covariance J Q J^T of the reported position (Appendix C, eq. C.9), element YZ; Q from the noise and quantisation of theta">
      <Real unit="mm2"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="covarianceZZ" valueReference="19" causality="output" variability="continuous" initial="calculated" description="Covariance J Q J^T of the reported position (Appendix C, eq. C.9), element ZZ; Q from the noise and quantisation of theta">
      <Real unit="mm2"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="outOfRange" valueReference="0" causality="output" variability="discrete" initial="calculated" description="The motion left the sensor's range (flexure stops, transducer stroke, converter clipping or the calibration fit's rising branch): the reported position saturates">
      <Boolean/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="design" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="1: two orthogonal cantilever beams with the 24 mm-stroke transducer; 2: cross flexure with the 9 mm one (Bebek 2008, 6.2)">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="design1BeamXLength" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="Design 1, X cantilever beam length L (fitted to Table 6.1, see the crate docs)">
      <Real unit="mm" start="25" min="1" max="200"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="design1BeamXGauge" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="Design 1, X beam: distance L_gauge from the free end to the gauge centre">
      <Real unit="mm" start="22.5" min="0.1" max="200"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="design1BeamXThickness" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="Design 1, X beam thickness d (fitted: Table 6.1's model strain)">
      <Real unit="mm" start="0.217" min="0.01" max="10"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="design1BeamXWidth" valueReference="23" causality="parameter" variability="fixed" initial="exact" description="Design 1, X beam width b (fitted: Table 6.1's model tip force)">
      <Real unit="mm" start="3.0" min="0.01" max="50"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="design1BeamXLever" valueReference="24" causality="parameter" variability="fixed" initial="exact" description="Design 1, X beam: tool length from the beam's free end to the tip at rest">
      <Real unit="mm" start="180" min="0" max="1000"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="design1BeamYLength" valueReference="25" causality="parameter" variability="fixed" initial="exact" description="Design 1, Y cantilever beam length L (fitted to Table 6.1, see the crate docs)">
      <Real unit="mm" start="25" min="1" max="200"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="design1BeamYGauge" valueReference="26" causality="parameter" variability="fixed" initial="exact" description="Design 1, Y beam: distance L_gauge from the free end to the gauge centre">
      <Real unit="mm" start="22.5" min="0.1" max="200"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="design1BeamYThickness" valueReference="27" causality="parameter" variability="fixed" initial="exact" description="Design 1, Y beam thickness d (fitted: Table 6.1's model strain)">
      <Real unit="mm" start="0.347" min="0.01" max="10"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="design1BeamYWidth" valueReference="28" causality="parameter" variability="fixed" initial="exact" description="Design 1, Y beam width b (fitted: Table 6.1's model tip force)">
      <Real unit="mm" start="1.6" min="0.01" max="50"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="design1BeamYLever" valueReference="29" causality="parameter" variability="fixed" initial="exact" description="Design 1, Y beam: tool length from the beam's free end to the tip at rest">
      <Real unit="mm" start="150" min="0" max="1000"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="design2CrossLength" valueReference="30" causality="parameter" variability="fixed" initial="exact" description="Design 2, half length L of a cross leg">
      <Real unit="mm" start="5" min="0.1" max="100"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="design2CrossGauge" valueReference="31" causality="parameter" variability="fixed" initial="exact" description="Design 2, gauge distance L_gauge from the cross centre (2L - 3L_gauge > 0)">
      <Real unit="mm" start="1.5" min="0" max="100"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="design2CrossThickness" valueReference="32" causality="parameter" variability="fixed" initial="exact" description="Design 2, cross leg thickness d (fitted: Table 6.1's model strain)">
      <Real unit="mm" start="0.178" min="0.01" max="10"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="design2CrossWidth" valueReference="33" causality="parameter" variability="fixed" initial="exact" description="Design 2, cross leg width b (fitted: Table 6.1's model tip force)">
      <Real unit="mm" start="2.7" min="0.01" max="50"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="design2TipLength" valueReference="34" causality="parameter" variability="fixed" initial="exact" description="Design 2, transducer length L_tip from the cross centre to the tip at rest">
      <Real unit="mm" start="61" min="1" max="1000"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="design1YoungsModulus" valueReference="35" causality="parameter" variability="fixed" initial="exact" description="Design 1: Young's modulus of the flexures (193 GPa: stainless steel, from the FEA of Fig 6.10)">
      <Real unit="Pa" start="193000000000.0" min="1000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="design1GaugeResistance" valueReference="36" causality="parameter" variability="fixed" initial="exact" description="Design 1: nominal gauge resistance R_G">
      <Real unit="Ohm" start="119.6" min="1" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="design1GaugeFactor" valueReference="37" causality="parameter" variability="fixed" initial="exact" description="Design 1: gauge factor GF">
      <Real unit="1" start="2.11" min="0.1" max="1000"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="design1LeadResistance" valueReference="38" causality="parameter" variability="fixed" initial="exact" description="Design 1: lead resistance R_L (the value with which eq. 6.1 gives eq. 6.2)">
      <Real unit="Ohm" start="2.569" min="0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="design1Gain" valueReference="39" causality="parameter" variability="fixed" initial="exact" description="Design 1: amplifier gain (SCXI-1121)">
      <Real unit="1" start="1000" min="0.001" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="design1TransducerResolution" valueReference="40" causality="parameter" variability="fixed" initial="exact" description="Design 1: linear transducer resolution">
      <Real unit="mm" start="0.0057" min="1e-06" max="1"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="design2YoungsModulus" valueReference="41" causality="parameter" variability="fixed" initial="exact" description="Design 2: Young's modulus of the flexures (193 GPa: stainless steel, from the FEA of Fig 6.10)">
      <Real unit="Pa" start="193000000000.0" min="1000000.0" max="1000000000000.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="design2GaugeResistance" valueReference="42" causality="parameter" variability="fixed" initial="exact" description="Design 2: nominal gauge resistance R_G">
      <Real unit="Ohm" start="540" min="1" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="design2GaugeFactor" valueReference="43" causality="parameter" variability="fixed" initial="exact" description="Design 2: gauge factor GF">
      <Real unit="1" start="140" min="0.1" max="1000"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="design2LeadResistance" valueReference="44" causality="parameter" variability="fixed" initial="exact" description="Design 2: lead resistance R_L (the value with which eq. 6.1 gives eq. 6.3)">
      <Real unit="Ohm" start="1.728" min="0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="design2Gain" valueReference="45" causality="parameter" variability="fixed" initial="exact" description="Design 2: amplifier gain (SCXI-1121)">
      <Real unit="1" start="10" min="0.001" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="design2TransducerResolution" valueReference="46" causality="parameter" variability="fixed" initial="exact" description="Design 2: linear transducer resolution">
      <Real unit="mm" start="0.0045" min="1e-06" max="1"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="excitation" valueReference="47" causality="parameter" variability="fixed" initial="exact" description="Bridge excitation V_ex">
      <Real unit="V" start="3.333" min="0.01" max="100"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="daqBits" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="DAQ resolution (bits; PCI-6023E: 12)">
      <Integer start="12" min="1" max="24"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="daqRange" valueReference="48" causality="parameter" variability="fixed" initial="exact" description="DAQ input range +/- (V): 2.65 V is what the resolutions of 6.3 imply (fitted; design 2 then clips beyond about 1.3 mm lateral, 7.5 V covers its range at 2.5 um)">
      <Real unit="V" start="2.65" min="1e-06" max="100"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="noise" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Add measurement noise (seeded)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="noiseDaq" valueReference="49" causality="parameter" variability="fixed" initial="exact" description="Noise at the DAQ input, standard deviation in converter codes">
      <Real unit="1" start="1.0" min="0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="noiseTransducer" valueReference="50" causality="parameter" variability="fixed" initial="exact" description="Transducer noise, standard deviation (the DVRTs' +/-1 um repeatability)">
      <Real unit="mm" start="0.001" min="0" max="10"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="seed" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Seed of the noise">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="resonanceFrequency" valueReference="51" causality="parameter" variability="fixed" initial="exact" description="Natural frequency of the lateral dynamics: with the damping below, flat to 10 Hz with the start of a resonant peak and 1-3 degrees of phase lag to 12-15 Hz (6.5)">
      <Real unit="Hz" start="25" min="0.01" max="100000.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="dampingRatio" valueReference="52" causality="parameter" variability="fixed" initial="exact" description="Damping ratio of the lateral dynamics">
      <Real unit="1" start="0.02" min="1e-06" max="10"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="transducerBandwidth" valueReference="53" causality="parameter" variability="fixed" initial="exact" description="Linear transducer bandwidth (both DVRTs: 7 kHz)">
      <Real unit="Hz" start="7000" min="0.01" max="10000000.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="hysteresis" valueReference="54" causality="parameter" variability="fixed" initial="exact" description="Hysteresis loop width as a fraction of the lateral range (0: none; Fig 6.21: design 1 under 0.03 at low frequency, design 2 about 0.05)">
      <Real unit="1" start="0" min="0" max="0.5"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="restOffsetX" valueReference="55" causality="parameter" variability="fixed" initial="exact" description="Heart minus tool at the sensor's rest (offset-nulled) pose, X: the tip displacement is heart - tool - restOffset">
      <Real unit="mm" start="0" min="-1000" max="1000"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="restOffsetY" valueReference="56" causality="parameter" variability="fixed" initial="exact" description="Heart minus tool at the sensor's rest (offset-nulled) pose, Y: the tip displacement is heart - tool - restOffset">
      <Real unit="mm" start="0" min="-1000" max="1000"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="restOffsetZ" valueReference="57" causality="parameter" variability="fixed" initial="exact" description="Heart minus tool at the sensor's rest (offset-nulled) pose, Z: the tip displacement is heart - tool - restOffset">
      <Real unit="mm" start="0" min="-1000" max="1000"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="heartEstimateX" valueReference="58" causality="output" variability="continuous" initial="calculated" description="The heart's point of interest as the sensor measures it, X, in the frame of the inputs: tool position (held over the step) + restOffset + reported position. Connect it where the heart position is needed to close the loop on the sensor">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="heartEstimateY" valueReference="59" causality="output" variability="continuous" initial="calculated" description="The heart's point of interest as the sensor measures it, Y, in the frame of the inputs: tool position (held over the step) + restOffset + reported position. Connect it where the heart position is needed to close the loop on the sensor">
      <Real unit="mm"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="heartEstimateZ" valueReference="60" causality="output" variability="continuous" initial="calculated" description="The heart's point of interest as the sensor measures it, Z, in the frame of the inputs: tool position (held over the step) + restOffset + reported position. Connect it where the heart position is needed to close the loop on the sensor">
      <Real unit="mm"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
