<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="RhmpcController"
  guid="{b1f0d6a2-5c1e-4f7a-9a53-1c2e7d8f4a60}"
  description="Per-axis control of the PHANToM Premium 1.5A for active relative motion canceling (Bebek 2008): the receding-horizon model predictive controller of 4.5-4.6 on the axes reduced by Schur balanced truncation (5.1), with the prediction observer (A.3), and the PD and pole-placement baselines of Appendix A; torque saturation and a safe mode that fades the feedforward out while the rhythm is irregular (3.2)."
  author="armc-fmi"
  version="0.1.0"
  generationTool="armc-fmi packager"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="RhmpcController"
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
    <Unit name="N.mm"><BaseUnit kg="1" m="2" s="-2" factor="0.001"/></Unit>
    <Unit name="N.mm/mm"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.mm.s/mm"><BaseUnit kg="1" m="1" s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="mm/s"><BaseUnit m="1" s="-1" factor="0.001"/></Unit>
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
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.0005"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="position1" valueReference="0" causality="input" variability="continuous" description="Measured end-effector position along axis 1 (mm; PhantomPlant position1)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="position2" valueReference="1" causality="input" variability="continuous" description="Measured end-effector position along axis 2 (mm; PhantomPlant position2)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="position3" valueReference="2" causality="input" variability="continuous" description="Measured end-effector position along axis 3 (mm; PhantomPlant position3)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="yEst1_0" valueReference="3" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 0 samples after the input time (mm; ReferenceEstimator estimateX0)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="yEst1_1" valueReference="4" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 1 samples after the input time (mm; ReferenceEstimator estimateX1)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="yEst1_2" valueReference="5" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 2 samples after the input time (mm; ReferenceEstimator estimateX2)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="yEst1_3" valueReference="6" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 3 samples after the input time (mm; ReferenceEstimator estimateX3)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="yEst1_4" valueReference="7" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 4 samples after the input time (mm; ReferenceEstimator estimateX4)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="yEst1_5" valueReference="8" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 5 samples after the input time (mm; ReferenceEstimator estimateX5)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="yEst1_6" valueReference="9" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 6 samples after the input time (mm; ReferenceEstimator estimateX6)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="yEst1_7" valueReference="10" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 7 samples after the input time (mm; ReferenceEstimator estimateX7)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="yEst1_8" valueReference="11" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 8 samples after the input time (mm; ReferenceEstimator estimateX8)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="yEst1_9" valueReference="12" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 9 samples after the input time (mm; ReferenceEstimator estimateX9)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="yEst1_10" valueReference="13" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 10 samples after the input time (mm; ReferenceEstimator estimateX10)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="yEst1_11" valueReference="14" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 11 samples after the input time (mm; ReferenceEstimator estimateX11)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="yEst1_12" valueReference="15" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 12 samples after the input time (mm; ReferenceEstimator estimateX12)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="yEst1_13" valueReference="16" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 13 samples after the input time (mm; ReferenceEstimator estimateX13)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="yEst1_14" valueReference="17" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 14 samples after the input time (mm; ReferenceEstimator estimateX14)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="yEst1_15" valueReference="18" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 15 samples after the input time (mm; ReferenceEstimator estimateX15)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="yEst1_16" valueReference="19" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 16 samples after the input time (mm; ReferenceEstimator estimateX16)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="yEst1_17" valueReference="20" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 17 samples after the input time (mm; ReferenceEstimator estimateX17)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="yEst1_18" valueReference="21" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 18 samples after the input time (mm; ReferenceEstimator estimateX18)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="yEst1_19" valueReference="22" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 19 samples after the input time (mm; ReferenceEstimator estimateX19)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="yEst1_20" valueReference="23" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 20 samples after the input time (mm; ReferenceEstimator estimateX20)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="yEst1_21" valueReference="24" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 21 samples after the input time (mm; ReferenceEstimator estimateX21)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="yEst1_22" valueReference="25" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 22 samples after the input time (mm; ReferenceEstimator estimateX22)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="yEst1_23" valueReference="26" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 23 samples after the input time (mm; ReferenceEstimator estimateX23)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="yEst1_24" valueReference="27" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 24 samples after the input time (mm; ReferenceEstimator estimateX24)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="yEst1_25" valueReference="28" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 25 samples after the input time (mm; ReferenceEstimator estimateX25)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="yEst1_26" valueReference="29" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 26 samples after the input time (mm; ReferenceEstimator estimateX26)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="yEst1_27" valueReference="30" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 27 samples after the input time (mm; ReferenceEstimator estimateX27)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="yEst1_28" valueReference="31" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 28 samples after the input time (mm; ReferenceEstimator estimateX28)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="yEst1_29" valueReference="32" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 29 samples after the input time (mm; ReferenceEstimator estimateX29)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="yEst1_30" valueReference="33" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 30 samples after the input time (mm; ReferenceEstimator estimateX30)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="yEst1_31" valueReference="34" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 31 samples after the input time (mm; ReferenceEstimator estimateX31)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="yEst1_32" valueReference="35" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 32 samples after the input time (mm; ReferenceEstimator estimateX32)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="yEst1_33" valueReference="36" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 33 samples after the input time (mm; ReferenceEstimator estimateX33)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="yEst1_34" valueReference="37" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 34 samples after the input time (mm; ReferenceEstimator estimateX34)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="yEst1_35" valueReference="38" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 35 samples after the input time (mm; ReferenceEstimator estimateX35)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="yEst1_36" valueReference="39" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 36 samples after the input time (mm; ReferenceEstimator estimateX36)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="yEst1_37" valueReference="40" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 37 samples after the input time (mm; ReferenceEstimator estimateX37)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="yEst1_38" valueReference="41" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 38 samples after the input time (mm; ReferenceEstimator estimateX38)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="yEst1_39" valueReference="42" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 39 samples after the input time (mm; ReferenceEstimator estimateX39)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="yEst1_40" valueReference="43" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 40 samples after the input time (mm; ReferenceEstimator estimateX40)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="yEst1_41" valueReference="44" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 41 samples after the input time (mm; ReferenceEstimator estimateX41)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="yEst1_42" valueReference="45" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 42 samples after the input time (mm; ReferenceEstimator estimateX42)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="yEst1_43" valueReference="46" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 43 samples after the input time (mm; ReferenceEstimator estimateX43)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="yEst1_44" valueReference="47" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 44 samples after the input time (mm; ReferenceEstimator estimateX44)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="yEst1_45" valueReference="48" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 45 samples after the input time (mm; ReferenceEstimator estimateX45)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="yEst1_46" valueReference="49" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 46 samples after the input time (mm; ReferenceEstimator estimateX46)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="yEst1_47" valueReference="50" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 47 samples after the input time (mm; ReferenceEstimator estimateX47)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="yEst1_48" valueReference="51" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 48 samples after the input time (mm; ReferenceEstimator estimateX48)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="yEst1_49" valueReference="52" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 49 samples after the input time (mm; ReferenceEstimator estimateX49)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="yEst1_50" valueReference="53" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 50 samples after the input time (mm; ReferenceEstimator estimateX50)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="yEst1_51" valueReference="54" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 51 samples after the input time (mm; ReferenceEstimator estimateX51)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="yEst1_52" valueReference="55" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 52 samples after the input time (mm; ReferenceEstimator estimateX52)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="yEst1_53" valueReference="56" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 53 samples after the input time (mm; ReferenceEstimator estimateX53)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="yEst1_54" valueReference="57" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 54 samples after the input time (mm; ReferenceEstimator estimateX54)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="yEst1_55" valueReference="58" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 55 samples after the input time (mm; ReferenceEstimator estimateX55)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="yEst1_56" valueReference="59" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 56 samples after the input time (mm; ReferenceEstimator estimateX56)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="yEst1_57" valueReference="60" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 57 samples after the input time (mm; ReferenceEstimator estimateX57)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="yEst1_58" valueReference="61" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 58 samples after the input time (mm; ReferenceEstimator estimateX58)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="yEst1_59" valueReference="62" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 59 samples after the input time (mm; ReferenceEstimator estimateX59)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="yEst1_60" valueReference="63" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 60 samples after the input time (mm; ReferenceEstimator estimateX60)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="yEst1_61" valueReference="64" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 61 samples after the input time (mm; ReferenceEstimator estimateX61)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="yEst1_62" valueReference="65" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 62 samples after the input time (mm; ReferenceEstimator estimateX62)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="yEst1_63" valueReference="66" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 63 samples after the input time (mm; ReferenceEstimator estimateX63)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="yEst1_64" valueReference="67" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 64 samples after the input time (mm; ReferenceEstimator estimateX64)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="yEst1_65" valueReference="68" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 65 samples after the input time (mm; ReferenceEstimator estimateX65)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="yEst1_66" valueReference="69" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 66 samples after the input time (mm; ReferenceEstimator estimateX66)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="yEst1_67" valueReference="70" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 67 samples after the input time (mm; ReferenceEstimator estimateX67)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="yEst1_68" valueReference="71" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 68 samples after the input time (mm; ReferenceEstimator estimateX68)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="yEst1_69" valueReference="72" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 69 samples after the input time (mm; ReferenceEstimator estimateX69)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="yEst1_70" valueReference="73" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 70 samples after the input time (mm; ReferenceEstimator estimateX70)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="yEst1_71" valueReference="74" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 71 samples after the input time (mm; ReferenceEstimator estimateX71)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="yEst1_72" valueReference="75" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 72 samples after the input time (mm; ReferenceEstimator estimateX72)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="yEst1_73" valueReference="76" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 73 samples after the input time (mm; ReferenceEstimator estimateX73)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="yEst1_74" valueReference="77" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 74 samples after the input time (mm; ReferenceEstimator estimateX74)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="yEst1_75" valueReference="78" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 75 samples after the input time (mm; ReferenceEstimator estimateX75)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="yEst1_76" valueReference="79" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 76 samples after the input time (mm; ReferenceEstimator estimateX76)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="yEst1_77" valueReference="80" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 77 samples after the input time (mm; ReferenceEstimator estimateX77)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="yEst1_78" valueReference="81" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 78 samples after the input time (mm; ReferenceEstimator estimateX78)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="yEst1_79" valueReference="82" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 79 samples after the input time (mm; ReferenceEstimator estimateX79)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="yEst1_80" valueReference="83" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 80 samples after the input time (mm; ReferenceEstimator estimateX80)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="yEst1_81" valueReference="84" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 81 samples after the input time (mm; ReferenceEstimator estimateX81)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="yEst1_82" valueReference="85" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 82 samples after the input time (mm; ReferenceEstimator estimateX82)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="yEst1_83" valueReference="86" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 83 samples after the input time (mm; ReferenceEstimator estimateX83)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="yEst1_84" valueReference="87" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 84 samples after the input time (mm; ReferenceEstimator estimateX84)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="yEst1_85" valueReference="88" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 85 samples after the input time (mm; ReferenceEstimator estimateX85)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="yEst1_86" valueReference="89" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 86 samples after the input time (mm; ReferenceEstimator estimateX86)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="yEst1_87" valueReference="90" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 87 samples after the input time (mm; ReferenceEstimator estimateX87)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="yEst1_88" valueReference="91" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 88 samples after the input time (mm; ReferenceEstimator estimateX88)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="yEst1_89" valueReference="92" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 89 samples after the input time (mm; ReferenceEstimator estimateX89)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="yEst1_90" valueReference="93" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 90 samples after the input time (mm; ReferenceEstimator estimateX90)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="yEst1_91" valueReference="94" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 91 samples after the input time (mm; ReferenceEstimator estimateX91)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="yEst1_92" valueReference="95" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 92 samples after the input time (mm; ReferenceEstimator estimateX92)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="yEst1_93" valueReference="96" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 93 samples after the input time (mm; ReferenceEstimator estimateX93)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="yEst1_94" valueReference="97" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 94 samples after the input time (mm; ReferenceEstimator estimateX94)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="yEst1_95" valueReference="98" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 95 samples after the input time (mm; ReferenceEstimator estimateX95)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="yEst1_96" valueReference="99" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 96 samples after the input time (mm; ReferenceEstimator estimateX96)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="yEst1_97" valueReference="100" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 97 samples after the input time (mm; ReferenceEstimator estimateX97)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="yEst1_98" valueReference="101" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 98 samples after the input time (mm; ReferenceEstimator estimateX98)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="yEst1_99" valueReference="102" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 99 samples after the input time (mm; ReferenceEstimator estimateX99)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="yEst1_100" valueReference="103" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 100 samples after the input time (mm; ReferenceEstimator estimateX100)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="yEst1_101" valueReference="104" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 101 samples after the input time (mm; ReferenceEstimator estimateX101)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="yEst1_102" valueReference="105" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 102 samples after the input time (mm; ReferenceEstimator estimateX102)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="yEst1_103" valueReference="106" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 103 samples after the input time (mm; ReferenceEstimator estimateX103)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="yEst1_104" valueReference="107" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 104 samples after the input time (mm; ReferenceEstimator estimateX104)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="yEst1_105" valueReference="108" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 105 samples after the input time (mm; ReferenceEstimator estimateX105)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="yEst1_106" valueReference="109" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 106 samples after the input time (mm; ReferenceEstimator estimateX106)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="yEst1_107" valueReference="110" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 107 samples after the input time (mm; ReferenceEstimator estimateX107)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="yEst1_108" valueReference="111" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 108 samples after the input time (mm; ReferenceEstimator estimateX108)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="yEst1_109" valueReference="112" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 109 samples after the input time (mm; ReferenceEstimator estimateX109)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="yEst1_110" valueReference="113" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 110 samples after the input time (mm; ReferenceEstimator estimateX110)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="yEst1_111" valueReference="114" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 111 samples after the input time (mm; ReferenceEstimator estimateX111)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="yEst1_112" valueReference="115" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 112 samples after the input time (mm; ReferenceEstimator estimateX112)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="yEst1_113" valueReference="116" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 113 samples after the input time (mm; ReferenceEstimator estimateX113)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="yEst1_114" valueReference="117" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 114 samples after the input time (mm; ReferenceEstimator estimateX114)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="yEst1_115" valueReference="118" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 115 samples after the input time (mm; ReferenceEstimator estimateX115)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="yEst1_116" valueReference="119" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 116 samples after the input time (mm; ReferenceEstimator estimateX116)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="yEst1_117" valueReference="120" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 117 samples after the input time (mm; ReferenceEstimator estimateX117)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="yEst1_118" valueReference="121" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 118 samples after the input time (mm; ReferenceEstimator estimateX118)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="yEst1_119" valueReference="122" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 119 samples after the input time (mm; ReferenceEstimator estimateX119)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="yEst1_120" valueReference="123" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 120 samples after the input time (mm; ReferenceEstimator estimateX120)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="yEst1_121" valueReference="124" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 121 samples after the input time (mm; ReferenceEstimator estimateX121)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="yEst1_122" valueReference="125" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 122 samples after the input time (mm; ReferenceEstimator estimateX122)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="yEst1_123" valueReference="126" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 123 samples after the input time (mm; ReferenceEstimator estimateX123)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="yEst1_124" valueReference="127" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 124 samples after the input time (mm; ReferenceEstimator estimateX124)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="yEst1_125" valueReference="128" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 125 samples after the input time (mm; ReferenceEstimator estimateX125)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="yEst1_126" valueReference="129" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 126 samples after the input time (mm; ReferenceEstimator estimateX126)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="yEst1_127" valueReference="130" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 127 samples after the input time (mm; ReferenceEstimator estimateX127)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="yEst1_128" valueReference="131" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 128 samples after the input time (mm; ReferenceEstimator estimateX128)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="yEst1_129" valueReference="132" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 129 samples after the input time (mm; ReferenceEstimator estimateX129)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="yEst1_130" valueReference="133" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 130 samples after the input time (mm; ReferenceEstimator estimateX130)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="yEst1_131" valueReference="134" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 131 samples after the input time (mm; ReferenceEstimator estimateX131)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="yEst1_132" valueReference="135" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 132 samples after the input time (mm; ReferenceEstimator estimateX132)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="yEst1_133" valueReference="136" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 133 samples after the input time (mm; ReferenceEstimator estimateX133)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="yEst1_134" valueReference="137" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 134 samples after the input time (mm; ReferenceEstimator estimateX134)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="yEst1_135" valueReference="138" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 135 samples after the input time (mm; ReferenceEstimator estimateX135)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="yEst1_136" valueReference="139" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 136 samples after the input time (mm; ReferenceEstimator estimateX136)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="yEst1_137" valueReference="140" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 137 samples after the input time (mm; ReferenceEstimator estimateX137)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="yEst1_138" valueReference="141" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 138 samples after the input time (mm; ReferenceEstimator estimateX138)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="yEst1_139" valueReference="142" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 139 samples after the input time (mm; ReferenceEstimator estimateX139)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="yEst1_140" valueReference="143" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 140 samples after the input time (mm; ReferenceEstimator estimateX140)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="yEst1_141" valueReference="144" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 141 samples after the input time (mm; ReferenceEstimator estimateX141)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="yEst1_142" valueReference="145" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 142 samples after the input time (mm; ReferenceEstimator estimateX142)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="yEst1_143" valueReference="146" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 143 samples after the input time (mm; ReferenceEstimator estimateX143)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="yEst1_144" valueReference="147" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 144 samples after the input time (mm; ReferenceEstimator estimateX144)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="yEst1_145" valueReference="148" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 145 samples after the input time (mm; ReferenceEstimator estimateX145)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="yEst1_146" valueReference="149" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 146 samples after the input time (mm; ReferenceEstimator estimateX146)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="yEst1_147" valueReference="150" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 147 samples after the input time (mm; ReferenceEstimator estimateX147)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="yEst1_148" valueReference="151" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 148 samples after the input time (mm; ReferenceEstimator estimateX148)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="yEst1_149" valueReference="152" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 149 samples after the input time (mm; ReferenceEstimator estimateX149)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="yEst1_150" valueReference="153" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 150 samples after the input time (mm; ReferenceEstimator estimateX150)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="yEst1_151" valueReference="154" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 151 samples after the input time (mm; ReferenceEstimator estimateX151)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="yEst1_152" valueReference="155" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 152 samples after the input time (mm; ReferenceEstimator estimateX152)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="yEst1_153" valueReference="156" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 153 samples after the input time (mm; ReferenceEstimator estimateX153)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="yEst1_154" valueReference="157" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 154 samples after the input time (mm; ReferenceEstimator estimateX154)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="yEst1_155" valueReference="158" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 155 samples after the input time (mm; ReferenceEstimator estimateX155)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="yEst1_156" valueReference="159" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 156 samples after the input time (mm; ReferenceEstimator estimateX156)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="yEst1_157" valueReference="160" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 157 samples after the input time (mm; ReferenceEstimator estimateX157)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="yEst1_158" valueReference="161" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 158 samples after the input time (mm; ReferenceEstimator estimateX158)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="yEst1_159" valueReference="162" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 159 samples after the input time (mm; ReferenceEstimator estimateX159)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="yEst1_160" valueReference="163" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 160 samples after the input time (mm; ReferenceEstimator estimateX160)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="yEst1_161" valueReference="164" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 161 samples after the input time (mm; ReferenceEstimator estimateX161)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="yEst1_162" valueReference="165" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 162 samples after the input time (mm; ReferenceEstimator estimateX162)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="yEst1_163" valueReference="166" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 163 samples after the input time (mm; ReferenceEstimator estimateX163)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="yEst1_164" valueReference="167" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 164 samples after the input time (mm; ReferenceEstimator estimateX164)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="yEst1_165" valueReference="168" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 165 samples after the input time (mm; ReferenceEstimator estimateX165)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="yEst1_166" valueReference="169" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 166 samples after the input time (mm; ReferenceEstimator estimateX166)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="yEst1_167" valueReference="170" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 167 samples after the input time (mm; ReferenceEstimator estimateX167)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="yEst1_168" valueReference="171" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 168 samples after the input time (mm; ReferenceEstimator estimateX168)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="yEst1_169" valueReference="172" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 169 samples after the input time (mm; ReferenceEstimator estimateX169)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="yEst1_170" valueReference="173" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 170 samples after the input time (mm; ReferenceEstimator estimateX170)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="yEst1_171" valueReference="174" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 171 samples after the input time (mm; ReferenceEstimator estimateX171)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="yEst1_172" valueReference="175" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 172 samples after the input time (mm; ReferenceEstimator estimateX172)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="yEst1_173" valueReference="176" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 173 samples after the input time (mm; ReferenceEstimator estimateX173)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="yEst1_174" valueReference="177" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 174 samples after the input time (mm; ReferenceEstimator estimateX174)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="yEst1_175" valueReference="178" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 175 samples after the input time (mm; ReferenceEstimator estimateX175)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="yEst1_176" valueReference="179" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 176 samples after the input time (mm; ReferenceEstimator estimateX176)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="yEst1_177" valueReference="180" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 177 samples after the input time (mm; ReferenceEstimator estimateX177)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="yEst1_178" valueReference="181" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 178 samples after the input time (mm; ReferenceEstimator estimateX178)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="yEst1_179" valueReference="182" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 179 samples after the input time (mm; ReferenceEstimator estimateX179)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="yEst1_180" valueReference="183" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 180 samples after the input time (mm; ReferenceEstimator estimateX180)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="yEst1_181" valueReference="184" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 181 samples after the input time (mm; ReferenceEstimator estimateX181)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="yEst1_182" valueReference="185" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 182 samples after the input time (mm; ReferenceEstimator estimateX182)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="yEst1_183" valueReference="186" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 183 samples after the input time (mm; ReferenceEstimator estimateX183)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="yEst1_184" valueReference="187" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 184 samples after the input time (mm; ReferenceEstimator estimateX184)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="yEst1_185" valueReference="188" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 185 samples after the input time (mm; ReferenceEstimator estimateX185)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="yEst1_186" valueReference="189" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 186 samples after the input time (mm; ReferenceEstimator estimateX186)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="yEst1_187" valueReference="190" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 187 samples after the input time (mm; ReferenceEstimator estimateX187)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="yEst1_188" valueReference="191" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 188 samples after the input time (mm; ReferenceEstimator estimateX188)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="yEst1_189" valueReference="192" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 189 samples after the input time (mm; ReferenceEstimator estimateX189)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="yEst1_190" valueReference="193" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 190 samples after the input time (mm; ReferenceEstimator estimateX190)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="yEst1_191" valueReference="194" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 191 samples after the input time (mm; ReferenceEstimator estimateX191)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="yEst1_192" valueReference="195" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 192 samples after the input time (mm; ReferenceEstimator estimateX192)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="yEst1_193" valueReference="196" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 193 samples after the input time (mm; ReferenceEstimator estimateX193)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="yEst1_194" valueReference="197" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 194 samples after the input time (mm; ReferenceEstimator estimateX194)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="yEst1_195" valueReference="198" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 195 samples after the input time (mm; ReferenceEstimator estimateX195)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="yEst1_196" valueReference="199" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 196 samples after the input time (mm; ReferenceEstimator estimateX196)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="yEst1_197" valueReference="200" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 197 samples after the input time (mm; ReferenceEstimator estimateX197)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="yEst1_198" valueReference="201" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 198 samples after the input time (mm; ReferenceEstimator estimateX198)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="yEst1_199" valueReference="202" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 199 samples after the input time (mm; ReferenceEstimator estimateX199)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="yEst1_200" valueReference="203" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 1, 200 samples after the input time (mm; ReferenceEstimator estimateX200)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="yEst2_0" valueReference="204" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 0 samples after the input time (mm; ReferenceEstimator estimateY0)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="yEst2_1" valueReference="205" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 1 samples after the input time (mm; ReferenceEstimator estimateY1)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="yEst2_2" valueReference="206" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 2 samples after the input time (mm; ReferenceEstimator estimateY2)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="yEst2_3" valueReference="207" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 3 samples after the input time (mm; ReferenceEstimator estimateY3)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="yEst2_4" valueReference="208" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 4 samples after the input time (mm; ReferenceEstimator estimateY4)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="yEst2_5" valueReference="209" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 5 samples after the input time (mm; ReferenceEstimator estimateY5)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="yEst2_6" valueReference="210" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 6 samples after the input time (mm; ReferenceEstimator estimateY6)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="yEst2_7" valueReference="211" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 7 samples after the input time (mm; ReferenceEstimator estimateY7)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="yEst2_8" valueReference="212" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 8 samples after the input time (mm; ReferenceEstimator estimateY8)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="yEst2_9" valueReference="213" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 9 samples after the input time (mm; ReferenceEstimator estimateY9)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="yEst2_10" valueReference="214" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 10 samples after the input time (mm; ReferenceEstimator estimateY10)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="yEst2_11" valueReference="215" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 11 samples after the input time (mm; ReferenceEstimator estimateY11)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="yEst2_12" valueReference="216" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 12 samples after the input time (mm; ReferenceEstimator estimateY12)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="yEst2_13" valueReference="217" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 13 samples after the input time (mm; ReferenceEstimator estimateY13)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="yEst2_14" valueReference="218" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 14 samples after the input time (mm; ReferenceEstimator estimateY14)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="yEst2_15" valueReference="219" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 15 samples after the input time (mm; ReferenceEstimator estimateY15)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="yEst2_16" valueReference="220" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 16 samples after the input time (mm; ReferenceEstimator estimateY16)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="yEst2_17" valueReference="221" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 17 samples after the input time (mm; ReferenceEstimator estimateY17)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="yEst2_18" valueReference="222" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 18 samples after the input time (mm; ReferenceEstimator estimateY18)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="yEst2_19" valueReference="223" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 19 samples after the input time (mm; ReferenceEstimator estimateY19)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="yEst2_20" valueReference="224" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 20 samples after the input time (mm; ReferenceEstimator estimateY20)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="yEst2_21" valueReference="225" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 21 samples after the input time (mm; ReferenceEstimator estimateY21)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="yEst2_22" valueReference="226" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 22 samples after the input time (mm; ReferenceEstimator estimateY22)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="yEst2_23" valueReference="227" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 23 samples after the input time (mm; ReferenceEstimator estimateY23)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="yEst2_24" valueReference="228" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 24 samples after the input time (mm; ReferenceEstimator estimateY24)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="yEst2_25" valueReference="229" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 25 samples after the input time (mm; ReferenceEstimator estimateY25)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="yEst2_26" valueReference="230" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 26 samples after the input time (mm; ReferenceEstimator estimateY26)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="yEst2_27" valueReference="231" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 27 samples after the input time (mm; ReferenceEstimator estimateY27)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="yEst2_28" valueReference="232" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 28 samples after the input time (mm; ReferenceEstimator estimateY28)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="yEst2_29" valueReference="233" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 29 samples after the input time (mm; ReferenceEstimator estimateY29)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="yEst2_30" valueReference="234" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 30 samples after the input time (mm; ReferenceEstimator estimateY30)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="yEst2_31" valueReference="235" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 31 samples after the input time (mm; ReferenceEstimator estimateY31)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="yEst2_32" valueReference="236" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 32 samples after the input time (mm; ReferenceEstimator estimateY32)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="yEst2_33" valueReference="237" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 33 samples after the input time (mm; ReferenceEstimator estimateY33)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="yEst2_34" valueReference="238" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 34 samples after the input time (mm; ReferenceEstimator estimateY34)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="yEst2_35" valueReference="239" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 35 samples after the input time (mm; ReferenceEstimator estimateY35)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="yEst2_36" valueReference="240" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 36 samples after the input time (mm; ReferenceEstimator estimateY36)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="yEst2_37" valueReference="241" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 37 samples after the input time (mm; ReferenceEstimator estimateY37)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="yEst2_38" valueReference="242" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 38 samples after the input time (mm; ReferenceEstimator estimateY38)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="yEst2_39" valueReference="243" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 39 samples after the input time (mm; ReferenceEstimator estimateY39)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="yEst2_40" valueReference="244" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 40 samples after the input time (mm; ReferenceEstimator estimateY40)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="yEst2_41" valueReference="245" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 41 samples after the input time (mm; ReferenceEstimator estimateY41)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="yEst2_42" valueReference="246" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 42 samples after the input time (mm; ReferenceEstimator estimateY42)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="yEst2_43" valueReference="247" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 43 samples after the input time (mm; ReferenceEstimator estimateY43)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="yEst2_44" valueReference="248" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 44 samples after the input time (mm; ReferenceEstimator estimateY44)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="yEst2_45" valueReference="249" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 45 samples after the input time (mm; ReferenceEstimator estimateY45)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="yEst2_46" valueReference="250" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 46 samples after the input time (mm; ReferenceEstimator estimateY46)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="yEst2_47" valueReference="251" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 47 samples after the input time (mm; ReferenceEstimator estimateY47)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="yEst2_48" valueReference="252" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 48 samples after the input time (mm; ReferenceEstimator estimateY48)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="yEst2_49" valueReference="253" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 49 samples after the input time (mm; ReferenceEstimator estimateY49)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="yEst2_50" valueReference="254" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 50 samples after the input time (mm; ReferenceEstimator estimateY50)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="yEst2_51" valueReference="255" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 51 samples after the input time (mm; ReferenceEstimator estimateY51)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="yEst2_52" valueReference="256" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 52 samples after the input time (mm; ReferenceEstimator estimateY52)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="yEst2_53" valueReference="257" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 53 samples after the input time (mm; ReferenceEstimator estimateY53)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="yEst2_54" valueReference="258" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 54 samples after the input time (mm; ReferenceEstimator estimateY54)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="yEst2_55" valueReference="259" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 55 samples after the input time (mm; ReferenceEstimator estimateY55)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="yEst2_56" valueReference="260" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 56 samples after the input time (mm; ReferenceEstimator estimateY56)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="yEst2_57" valueReference="261" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 57 samples after the input time (mm; ReferenceEstimator estimateY57)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="yEst2_58" valueReference="262" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 58 samples after the input time (mm; ReferenceEstimator estimateY58)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="yEst2_59" valueReference="263" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 59 samples after the input time (mm; ReferenceEstimator estimateY59)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="yEst2_60" valueReference="264" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 60 samples after the input time (mm; ReferenceEstimator estimateY60)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="yEst2_61" valueReference="265" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 61 samples after the input time (mm; ReferenceEstimator estimateY61)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="yEst2_62" valueReference="266" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 62 samples after the input time (mm; ReferenceEstimator estimateY62)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="yEst2_63" valueReference="267" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 63 samples after the input time (mm; ReferenceEstimator estimateY63)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="yEst2_64" valueReference="268" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 64 samples after the input time (mm; ReferenceEstimator estimateY64)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="yEst2_65" valueReference="269" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 65 samples after the input time (mm; ReferenceEstimator estimateY65)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="yEst2_66" valueReference="270" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 66 samples after the input time (mm; ReferenceEstimator estimateY66)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="yEst2_67" valueReference="271" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 67 samples after the input time (mm; ReferenceEstimator estimateY67)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="yEst2_68" valueReference="272" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 68 samples after the input time (mm; ReferenceEstimator estimateY68)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="yEst2_69" valueReference="273" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 69 samples after the input time (mm; ReferenceEstimator estimateY69)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="yEst2_70" valueReference="274" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 70 samples after the input time (mm; ReferenceEstimator estimateY70)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="yEst2_71" valueReference="275" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 71 samples after the input time (mm; ReferenceEstimator estimateY71)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="yEst2_72" valueReference="276" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 72 samples after the input time (mm; ReferenceEstimator estimateY72)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="yEst2_73" valueReference="277" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 73 samples after the input time (mm; ReferenceEstimator estimateY73)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="yEst2_74" valueReference="278" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 74 samples after the input time (mm; ReferenceEstimator estimateY74)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="yEst2_75" valueReference="279" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 75 samples after the input time (mm; ReferenceEstimator estimateY75)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="yEst2_76" valueReference="280" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 76 samples after the input time (mm; ReferenceEstimator estimateY76)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="yEst2_77" valueReference="281" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 77 samples after the input time (mm; ReferenceEstimator estimateY77)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="yEst2_78" valueReference="282" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 78 samples after the input time (mm; ReferenceEstimator estimateY78)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="yEst2_79" valueReference="283" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 79 samples after the input time (mm; ReferenceEstimator estimateY79)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="yEst2_80" valueReference="284" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 80 samples after the input time (mm; ReferenceEstimator estimateY80)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="yEst2_81" valueReference="285" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 81 samples after the input time (mm; ReferenceEstimator estimateY81)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="yEst2_82" valueReference="286" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 82 samples after the input time (mm; ReferenceEstimator estimateY82)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="yEst2_83" valueReference="287" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 83 samples after the input time (mm; ReferenceEstimator estimateY83)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="yEst2_84" valueReference="288" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 84 samples after the input time (mm; ReferenceEstimator estimateY84)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="yEst2_85" valueReference="289" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 85 samples after the input time (mm; ReferenceEstimator estimateY85)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="yEst2_86" valueReference="290" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 86 samples after the input time (mm; ReferenceEstimator estimateY86)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="yEst2_87" valueReference="291" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 87 samples after the input time (mm; ReferenceEstimator estimateY87)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="yEst2_88" valueReference="292" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 88 samples after the input time (mm; ReferenceEstimator estimateY88)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="yEst2_89" valueReference="293" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 89 samples after the input time (mm; ReferenceEstimator estimateY89)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="yEst2_90" valueReference="294" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 90 samples after the input time (mm; ReferenceEstimator estimateY90)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="yEst2_91" valueReference="295" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 91 samples after the input time (mm; ReferenceEstimator estimateY91)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="yEst2_92" valueReference="296" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 92 samples after the input time (mm; ReferenceEstimator estimateY92)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="yEst2_93" valueReference="297" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 93 samples after the input time (mm; ReferenceEstimator estimateY93)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="yEst2_94" valueReference="298" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 94 samples after the input time (mm; ReferenceEstimator estimateY94)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="yEst2_95" valueReference="299" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 95 samples after the input time (mm; ReferenceEstimator estimateY95)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="yEst2_96" valueReference="300" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 96 samples after the input time (mm; ReferenceEstimator estimateY96)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="yEst2_97" valueReference="301" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 97 samples after the input time (mm; ReferenceEstimator estimateY97)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="yEst2_98" valueReference="302" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 98 samples after the input time (mm; ReferenceEstimator estimateY98)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="yEst2_99" valueReference="303" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 99 samples after the input time (mm; ReferenceEstimator estimateY99)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="yEst2_100" valueReference="304" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 100 samples after the input time (mm; ReferenceEstimator estimateY100)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="yEst2_101" valueReference="305" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 101 samples after the input time (mm; ReferenceEstimator estimateY101)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="yEst2_102" valueReference="306" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 102 samples after the input time (mm; ReferenceEstimator estimateY102)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="yEst2_103" valueReference="307" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 103 samples after the input time (mm; ReferenceEstimator estimateY103)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="yEst2_104" valueReference="308" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 104 samples after the input time (mm; ReferenceEstimator estimateY104)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="yEst2_105" valueReference="309" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 105 samples after the input time (mm; ReferenceEstimator estimateY105)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="yEst2_106" valueReference="310" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 106 samples after the input time (mm; ReferenceEstimator estimateY106)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="yEst2_107" valueReference="311" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 107 samples after the input time (mm; ReferenceEstimator estimateY107)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="yEst2_108" valueReference="312" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 108 samples after the input time (mm; ReferenceEstimator estimateY108)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="yEst2_109" valueReference="313" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 109 samples after the input time (mm; ReferenceEstimator estimateY109)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="yEst2_110" valueReference="314" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 110 samples after the input time (mm; ReferenceEstimator estimateY110)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="yEst2_111" valueReference="315" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 111 samples after the input time (mm; ReferenceEstimator estimateY111)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="yEst2_112" valueReference="316" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 112 samples after the input time (mm; ReferenceEstimator estimateY112)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="yEst2_113" valueReference="317" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 113 samples after the input time (mm; ReferenceEstimator estimateY113)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="yEst2_114" valueReference="318" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 114 samples after the input time (mm; ReferenceEstimator estimateY114)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="yEst2_115" valueReference="319" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 115 samples after the input time (mm; ReferenceEstimator estimateY115)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="yEst2_116" valueReference="320" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 116 samples after the input time (mm; ReferenceEstimator estimateY116)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="yEst2_117" valueReference="321" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 117 samples after the input time (mm; ReferenceEstimator estimateY117)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="yEst2_118" valueReference="322" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 118 samples after the input time (mm; ReferenceEstimator estimateY118)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="yEst2_119" valueReference="323" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 119 samples after the input time (mm; ReferenceEstimator estimateY119)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="yEst2_120" valueReference="324" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 120 samples after the input time (mm; ReferenceEstimator estimateY120)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="yEst2_121" valueReference="325" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 121 samples after the input time (mm; ReferenceEstimator estimateY121)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="yEst2_122" valueReference="326" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 122 samples after the input time (mm; ReferenceEstimator estimateY122)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="yEst2_123" valueReference="327" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 123 samples after the input time (mm; ReferenceEstimator estimateY123)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="yEst2_124" valueReference="328" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 124 samples after the input time (mm; ReferenceEstimator estimateY124)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="yEst2_125" valueReference="329" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 125 samples after the input time (mm; ReferenceEstimator estimateY125)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="yEst2_126" valueReference="330" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 126 samples after the input time (mm; ReferenceEstimator estimateY126)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="yEst2_127" valueReference="331" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 127 samples after the input time (mm; ReferenceEstimator estimateY127)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="yEst2_128" valueReference="332" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 128 samples after the input time (mm; ReferenceEstimator estimateY128)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="yEst2_129" valueReference="333" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 129 samples after the input time (mm; ReferenceEstimator estimateY129)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="yEst2_130" valueReference="334" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 130 samples after the input time (mm; ReferenceEstimator estimateY130)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="yEst2_131" valueReference="335" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 131 samples after the input time (mm; ReferenceEstimator estimateY131)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="yEst2_132" valueReference="336" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 132 samples after the input time (mm; ReferenceEstimator estimateY132)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="yEst2_133" valueReference="337" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 133 samples after the input time (mm; ReferenceEstimator estimateY133)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="yEst2_134" valueReference="338" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 134 samples after the input time (mm; ReferenceEstimator estimateY134)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="yEst2_135" valueReference="339" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 135 samples after the input time (mm; ReferenceEstimator estimateY135)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="yEst2_136" valueReference="340" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 136 samples after the input time (mm; ReferenceEstimator estimateY136)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="yEst2_137" valueReference="341" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 137 samples after the input time (mm; ReferenceEstimator estimateY137)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="yEst2_138" valueReference="342" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 138 samples after the input time (mm; ReferenceEstimator estimateY138)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="yEst2_139" valueReference="343" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 139 samples after the input time (mm; ReferenceEstimator estimateY139)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="yEst2_140" valueReference="344" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 140 samples after the input time (mm; ReferenceEstimator estimateY140)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="yEst2_141" valueReference="345" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 141 samples after the input time (mm; ReferenceEstimator estimateY141)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="yEst2_142" valueReference="346" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 142 samples after the input time (mm; ReferenceEstimator estimateY142)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="yEst2_143" valueReference="347" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 143 samples after the input time (mm; ReferenceEstimator estimateY143)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="yEst2_144" valueReference="348" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 144 samples after the input time (mm; ReferenceEstimator estimateY144)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="yEst2_145" valueReference="349" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 145 samples after the input time (mm; ReferenceEstimator estimateY145)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="yEst2_146" valueReference="350" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 146 samples after the input time (mm; ReferenceEstimator estimateY146)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="yEst2_147" valueReference="351" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 147 samples after the input time (mm; ReferenceEstimator estimateY147)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="yEst2_148" valueReference="352" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 148 samples after the input time (mm; ReferenceEstimator estimateY148)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="yEst2_149" valueReference="353" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 149 samples after the input time (mm; ReferenceEstimator estimateY149)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="yEst2_150" valueReference="354" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 150 samples after the input time (mm; ReferenceEstimator estimateY150)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="yEst2_151" valueReference="355" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 151 samples after the input time (mm; ReferenceEstimator estimateY151)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="yEst2_152" valueReference="356" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 152 samples after the input time (mm; ReferenceEstimator estimateY152)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="yEst2_153" valueReference="357" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 153 samples after the input time (mm; ReferenceEstimator estimateY153)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="yEst2_154" valueReference="358" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 154 samples after the input time (mm; ReferenceEstimator estimateY154)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="yEst2_155" valueReference="359" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 155 samples after the input time (mm; ReferenceEstimator estimateY155)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="yEst2_156" valueReference="360" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 156 samples after the input time (mm; ReferenceEstimator estimateY156)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="yEst2_157" valueReference="361" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 157 samples after the input time (mm; ReferenceEstimator estimateY157)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="yEst2_158" valueReference="362" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 158 samples after the input time (mm; ReferenceEstimator estimateY158)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="yEst2_159" valueReference="363" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 159 samples after the input time (mm; ReferenceEstimator estimateY159)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="yEst2_160" valueReference="364" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 160 samples after the input time (mm; ReferenceEstimator estimateY160)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="yEst2_161" valueReference="365" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 161 samples after the input time (mm; ReferenceEstimator estimateY161)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="yEst2_162" valueReference="366" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 162 samples after the input time (mm; ReferenceEstimator estimateY162)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="yEst2_163" valueReference="367" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 163 samples after the input time (mm; ReferenceEstimator estimateY163)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="yEst2_164" valueReference="368" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 164 samples after the input time (mm; ReferenceEstimator estimateY164)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="yEst2_165" valueReference="369" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 165 samples after the input time (mm; ReferenceEstimator estimateY165)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="yEst2_166" valueReference="370" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 166 samples after the input time (mm; ReferenceEstimator estimateY166)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="yEst2_167" valueReference="371" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 167 samples after the input time (mm; ReferenceEstimator estimateY167)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="yEst2_168" valueReference="372" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 168 samples after the input time (mm; ReferenceEstimator estimateY168)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="yEst2_169" valueReference="373" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 169 samples after the input time (mm; ReferenceEstimator estimateY169)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="yEst2_170" valueReference="374" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 170 samples after the input time (mm; ReferenceEstimator estimateY170)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="yEst2_171" valueReference="375" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 171 samples after the input time (mm; ReferenceEstimator estimateY171)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="yEst2_172" valueReference="376" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 172 samples after the input time (mm; ReferenceEstimator estimateY172)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="yEst2_173" valueReference="377" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 173 samples after the input time (mm; ReferenceEstimator estimateY173)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="yEst2_174" valueReference="378" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 174 samples after the input time (mm; ReferenceEstimator estimateY174)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="yEst2_175" valueReference="379" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 175 samples after the input time (mm; ReferenceEstimator estimateY175)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="yEst2_176" valueReference="380" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 176 samples after the input time (mm; ReferenceEstimator estimateY176)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="yEst2_177" valueReference="381" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 177 samples after the input time (mm; ReferenceEstimator estimateY177)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="yEst2_178" valueReference="382" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 178 samples after the input time (mm; ReferenceEstimator estimateY178)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="yEst2_179" valueReference="383" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 179 samples after the input time (mm; ReferenceEstimator estimateY179)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="yEst2_180" valueReference="384" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 180 samples after the input time (mm; ReferenceEstimator estimateY180)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="yEst2_181" valueReference="385" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 181 samples after the input time (mm; ReferenceEstimator estimateY181)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="yEst2_182" valueReference="386" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 182 samples after the input time (mm; ReferenceEstimator estimateY182)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="yEst2_183" valueReference="387" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 183 samples after the input time (mm; ReferenceEstimator estimateY183)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="yEst2_184" valueReference="388" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 184 samples after the input time (mm; ReferenceEstimator estimateY184)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="yEst2_185" valueReference="389" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 185 samples after the input time (mm; ReferenceEstimator estimateY185)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="yEst2_186" valueReference="390" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 186 samples after the input time (mm; ReferenceEstimator estimateY186)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="yEst2_187" valueReference="391" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 187 samples after the input time (mm; ReferenceEstimator estimateY187)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="yEst2_188" valueReference="392" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 188 samples after the input time (mm; ReferenceEstimator estimateY188)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="yEst2_189" valueReference="393" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 189 samples after the input time (mm; ReferenceEstimator estimateY189)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="yEst2_190" valueReference="394" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 190 samples after the input time (mm; ReferenceEstimator estimateY190)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="yEst2_191" valueReference="395" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 191 samples after the input time (mm; ReferenceEstimator estimateY191)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="yEst2_192" valueReference="396" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 192 samples after the input time (mm; ReferenceEstimator estimateY192)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="yEst2_193" valueReference="397" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 193 samples after the input time (mm; ReferenceEstimator estimateY193)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="yEst2_194" valueReference="398" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 194 samples after the input time (mm; ReferenceEstimator estimateY194)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="yEst2_195" valueReference="399" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 195 samples after the input time (mm; ReferenceEstimator estimateY195)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="yEst2_196" valueReference="400" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 196 samples after the input time (mm; ReferenceEstimator estimateY196)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="yEst2_197" valueReference="401" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 197 samples after the input time (mm; ReferenceEstimator estimateY197)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="yEst2_198" valueReference="402" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 198 samples after the input time (mm; ReferenceEstimator estimateY198)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="yEst2_199" valueReference="403" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 199 samples after the input time (mm; ReferenceEstimator estimateY199)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="yEst2_200" valueReference="404" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 2, 200 samples after the input time (mm; ReferenceEstimator estimateY200)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="yEst3_0" valueReference="405" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 0 samples after the input time (mm; ReferenceEstimator estimateZ0)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="yEst3_1" valueReference="406" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 1 samples after the input time (mm; ReferenceEstimator estimateZ1)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="yEst3_2" valueReference="407" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 2 samples after the input time (mm; ReferenceEstimator estimateZ2)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="yEst3_3" valueReference="408" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 3 samples after the input time (mm; ReferenceEstimator estimateZ3)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="yEst3_4" valueReference="409" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 4 samples after the input time (mm; ReferenceEstimator estimateZ4)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="yEst3_5" valueReference="410" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 5 samples after the input time (mm; ReferenceEstimator estimateZ5)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="yEst3_6" valueReference="411" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 6 samples after the input time (mm; ReferenceEstimator estimateZ6)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="yEst3_7" valueReference="412" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 7 samples after the input time (mm; ReferenceEstimator estimateZ7)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="yEst3_8" valueReference="413" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 8 samples after the input time (mm; ReferenceEstimator estimateZ8)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="yEst3_9" valueReference="414" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 9 samples after the input time (mm; ReferenceEstimator estimateZ9)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="yEst3_10" valueReference="415" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 10 samples after the input time (mm; ReferenceEstimator estimateZ10)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="yEst3_11" valueReference="416" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 11 samples after the input time (mm; ReferenceEstimator estimateZ11)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="yEst3_12" valueReference="417" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 12 samples after the input time (mm; ReferenceEstimator estimateZ12)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="yEst3_13" valueReference="418" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 13 samples after the input time (mm; ReferenceEstimator estimateZ13)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="yEst3_14" valueReference="419" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 14 samples after the input time (mm; ReferenceEstimator estimateZ14)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="yEst3_15" valueReference="420" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 15 samples after the input time (mm; ReferenceEstimator estimateZ15)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="yEst3_16" valueReference="421" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 16 samples after the input time (mm; ReferenceEstimator estimateZ16)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="yEst3_17" valueReference="422" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 17 samples after the input time (mm; ReferenceEstimator estimateZ17)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="yEst3_18" valueReference="423" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 18 samples after the input time (mm; ReferenceEstimator estimateZ18)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="yEst3_19" valueReference="424" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 19 samples after the input time (mm; ReferenceEstimator estimateZ19)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="yEst3_20" valueReference="425" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 20 samples after the input time (mm; ReferenceEstimator estimateZ20)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="yEst3_21" valueReference="426" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 21 samples after the input time (mm; ReferenceEstimator estimateZ21)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="yEst3_22" valueReference="427" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 22 samples after the input time (mm; ReferenceEstimator estimateZ22)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="yEst3_23" valueReference="428" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 23 samples after the input time (mm; ReferenceEstimator estimateZ23)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="yEst3_24" valueReference="429" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 24 samples after the input time (mm; ReferenceEstimator estimateZ24)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="yEst3_25" valueReference="430" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 25 samples after the input time (mm; ReferenceEstimator estimateZ25)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="yEst3_26" valueReference="431" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 26 samples after the input time (mm; ReferenceEstimator estimateZ26)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="yEst3_27" valueReference="432" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 27 samples after the input time (mm; ReferenceEstimator estimateZ27)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="yEst3_28" valueReference="433" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 28 samples after the input time (mm; ReferenceEstimator estimateZ28)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="yEst3_29" valueReference="434" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 29 samples after the input time (mm; ReferenceEstimator estimateZ29)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="yEst3_30" valueReference="435" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 30 samples after the input time (mm; ReferenceEstimator estimateZ30)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="yEst3_31" valueReference="436" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 31 samples after the input time (mm; ReferenceEstimator estimateZ31)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="yEst3_32" valueReference="437" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 32 samples after the input time (mm; ReferenceEstimator estimateZ32)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="yEst3_33" valueReference="438" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 33 samples after the input time (mm; ReferenceEstimator estimateZ33)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="yEst3_34" valueReference="439" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 34 samples after the input time (mm; ReferenceEstimator estimateZ34)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="yEst3_35" valueReference="440" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 35 samples after the input time (mm; ReferenceEstimator estimateZ35)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="yEst3_36" valueReference="441" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 36 samples after the input time (mm; ReferenceEstimator estimateZ36)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="yEst3_37" valueReference="442" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 37 samples after the input time (mm; ReferenceEstimator estimateZ37)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="yEst3_38" valueReference="443" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 38 samples after the input time (mm; ReferenceEstimator estimateZ38)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="yEst3_39" valueReference="444" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 39 samples after the input time (mm; ReferenceEstimator estimateZ39)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="yEst3_40" valueReference="445" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 40 samples after the input time (mm; ReferenceEstimator estimateZ40)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="yEst3_41" valueReference="446" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 41 samples after the input time (mm; ReferenceEstimator estimateZ41)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="yEst3_42" valueReference="447" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 42 samples after the input time (mm; ReferenceEstimator estimateZ42)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="yEst3_43" valueReference="448" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 43 samples after the input time (mm; ReferenceEstimator estimateZ43)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="yEst3_44" valueReference="449" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 44 samples after the input time (mm; ReferenceEstimator estimateZ44)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="yEst3_45" valueReference="450" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 45 samples after the input time (mm; ReferenceEstimator estimateZ45)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="yEst3_46" valueReference="451" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 46 samples after the input time (mm; ReferenceEstimator estimateZ46)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="yEst3_47" valueReference="452" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 47 samples after the input time (mm; ReferenceEstimator estimateZ47)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="yEst3_48" valueReference="453" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 48 samples after the input time (mm; ReferenceEstimator estimateZ48)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="yEst3_49" valueReference="454" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 49 samples after the input time (mm; ReferenceEstimator estimateZ49)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="yEst3_50" valueReference="455" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 50 samples after the input time (mm; ReferenceEstimator estimateZ50)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="yEst3_51" valueReference="456" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 51 samples after the input time (mm; ReferenceEstimator estimateZ51)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="yEst3_52" valueReference="457" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 52 samples after the input time (mm; ReferenceEstimator estimateZ52)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="yEst3_53" valueReference="458" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 53 samples after the input time (mm; ReferenceEstimator estimateZ53)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="yEst3_54" valueReference="459" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 54 samples after the input time (mm; ReferenceEstimator estimateZ54)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="yEst3_55" valueReference="460" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 55 samples after the input time (mm; ReferenceEstimator estimateZ55)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="yEst3_56" valueReference="461" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 56 samples after the input time (mm; ReferenceEstimator estimateZ56)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="yEst3_57" valueReference="462" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 57 samples after the input time (mm; ReferenceEstimator estimateZ57)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="yEst3_58" valueReference="463" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 58 samples after the input time (mm; ReferenceEstimator estimateZ58)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="yEst3_59" valueReference="464" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 59 samples after the input time (mm; ReferenceEstimator estimateZ59)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="yEst3_60" valueReference="465" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 60 samples after the input time (mm; ReferenceEstimator estimateZ60)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="yEst3_61" valueReference="466" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 61 samples after the input time (mm; ReferenceEstimator estimateZ61)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="yEst3_62" valueReference="467" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 62 samples after the input time (mm; ReferenceEstimator estimateZ62)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="yEst3_63" valueReference="468" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 63 samples after the input time (mm; ReferenceEstimator estimateZ63)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="yEst3_64" valueReference="469" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 64 samples after the input time (mm; ReferenceEstimator estimateZ64)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="yEst3_65" valueReference="470" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 65 samples after the input time (mm; ReferenceEstimator estimateZ65)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="yEst3_66" valueReference="471" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 66 samples after the input time (mm; ReferenceEstimator estimateZ66)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="yEst3_67" valueReference="472" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 67 samples after the input time (mm; ReferenceEstimator estimateZ67)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="yEst3_68" valueReference="473" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 68 samples after the input time (mm; ReferenceEstimator estimateZ68)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="yEst3_69" valueReference="474" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 69 samples after the input time (mm; ReferenceEstimator estimateZ69)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="yEst3_70" valueReference="475" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 70 samples after the input time (mm; ReferenceEstimator estimateZ70)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="yEst3_71" valueReference="476" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 71 samples after the input time (mm; ReferenceEstimator estimateZ71)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="yEst3_72" valueReference="477" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 72 samples after the input time (mm; ReferenceEstimator estimateZ72)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="yEst3_73" valueReference="478" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 73 samples after the input time (mm; ReferenceEstimator estimateZ73)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="yEst3_74" valueReference="479" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 74 samples after the input time (mm; ReferenceEstimator estimateZ74)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="yEst3_75" valueReference="480" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 75 samples after the input time (mm; ReferenceEstimator estimateZ75)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="yEst3_76" valueReference="481" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 76 samples after the input time (mm; ReferenceEstimator estimateZ76)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="yEst3_77" valueReference="482" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 77 samples after the input time (mm; ReferenceEstimator estimateZ77)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="yEst3_78" valueReference="483" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 78 samples after the input time (mm; ReferenceEstimator estimateZ78)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="yEst3_79" valueReference="484" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 79 samples after the input time (mm; ReferenceEstimator estimateZ79)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="yEst3_80" valueReference="485" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 80 samples after the input time (mm; ReferenceEstimator estimateZ80)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="yEst3_81" valueReference="486" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 81 samples after the input time (mm; ReferenceEstimator estimateZ81)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="yEst3_82" valueReference="487" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 82 samples after the input time (mm; ReferenceEstimator estimateZ82)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="yEst3_83" valueReference="488" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 83 samples after the input time (mm; ReferenceEstimator estimateZ83)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="yEst3_84" valueReference="489" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 84 samples after the input time (mm; ReferenceEstimator estimateZ84)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="yEst3_85" valueReference="490" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 85 samples after the input time (mm; ReferenceEstimator estimateZ85)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="yEst3_86" valueReference="491" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 86 samples after the input time (mm; ReferenceEstimator estimateZ86)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="yEst3_87" valueReference="492" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 87 samples after the input time (mm; ReferenceEstimator estimateZ87)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="yEst3_88" valueReference="493" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 88 samples after the input time (mm; ReferenceEstimator estimateZ88)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="yEst3_89" valueReference="494" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 89 samples after the input time (mm; ReferenceEstimator estimateZ89)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="yEst3_90" valueReference="495" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 90 samples after the input time (mm; ReferenceEstimator estimateZ90)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="yEst3_91" valueReference="496" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 91 samples after the input time (mm; ReferenceEstimator estimateZ91)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="yEst3_92" valueReference="497" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 92 samples after the input time (mm; ReferenceEstimator estimateZ92)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="yEst3_93" valueReference="498" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 93 samples after the input time (mm; ReferenceEstimator estimateZ93)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="yEst3_94" valueReference="499" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 94 samples after the input time (mm; ReferenceEstimator estimateZ94)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="yEst3_95" valueReference="500" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 95 samples after the input time (mm; ReferenceEstimator estimateZ95)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="yEst3_96" valueReference="501" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 96 samples after the input time (mm; ReferenceEstimator estimateZ96)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="yEst3_97" valueReference="502" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 97 samples after the input time (mm; ReferenceEstimator estimateZ97)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="yEst3_98" valueReference="503" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 98 samples after the input time (mm; ReferenceEstimator estimateZ98)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="yEst3_99" valueReference="504" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 99 samples after the input time (mm; ReferenceEstimator estimateZ99)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="yEst3_100" valueReference="505" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 100 samples after the input time (mm; ReferenceEstimator estimateZ100)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="yEst3_101" valueReference="506" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 101 samples after the input time (mm; ReferenceEstimator estimateZ101)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="yEst3_102" valueReference="507" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 102 samples after the input time (mm; ReferenceEstimator estimateZ102)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="yEst3_103" valueReference="508" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 103 samples after the input time (mm; ReferenceEstimator estimateZ103)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="yEst3_104" valueReference="509" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 104 samples after the input time (mm; ReferenceEstimator estimateZ104)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="yEst3_105" valueReference="510" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 105 samples after the input time (mm; ReferenceEstimator estimateZ105)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="yEst3_106" valueReference="511" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 106 samples after the input time (mm; ReferenceEstimator estimateZ106)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="yEst3_107" valueReference="512" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 107 samples after the input time (mm; ReferenceEstimator estimateZ107)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="yEst3_108" valueReference="513" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 108 samples after the input time (mm; ReferenceEstimator estimateZ108)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="yEst3_109" valueReference="514" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 109 samples after the input time (mm; ReferenceEstimator estimateZ109)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="yEst3_110" valueReference="515" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 110 samples after the input time (mm; ReferenceEstimator estimateZ110)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="yEst3_111" valueReference="516" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 111 samples after the input time (mm; ReferenceEstimator estimateZ111)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="yEst3_112" valueReference="517" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 112 samples after the input time (mm; ReferenceEstimator estimateZ112)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="yEst3_113" valueReference="518" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 113 samples after the input time (mm; ReferenceEstimator estimateZ113)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="yEst3_114" valueReference="519" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 114 samples after the input time (mm; ReferenceEstimator estimateZ114)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="yEst3_115" valueReference="520" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 115 samples after the input time (mm; ReferenceEstimator estimateZ115)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="yEst3_116" valueReference="521" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 116 samples after the input time (mm; ReferenceEstimator estimateZ116)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="yEst3_117" valueReference="522" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 117 samples after the input time (mm; ReferenceEstimator estimateZ117)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="yEst3_118" valueReference="523" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 118 samples after the input time (mm; ReferenceEstimator estimateZ118)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="yEst3_119" valueReference="524" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 119 samples after the input time (mm; ReferenceEstimator estimateZ119)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="yEst3_120" valueReference="525" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 120 samples after the input time (mm; ReferenceEstimator estimateZ120)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="yEst3_121" valueReference="526" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 121 samples after the input time (mm; ReferenceEstimator estimateZ121)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="yEst3_122" valueReference="527" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 122 samples after the input time (mm; ReferenceEstimator estimateZ122)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="yEst3_123" valueReference="528" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 123 samples after the input time (mm; ReferenceEstimator estimateZ123)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="yEst3_124" valueReference="529" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 124 samples after the input time (mm; ReferenceEstimator estimateZ124)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="yEst3_125" valueReference="530" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 125 samples after the input time (mm; ReferenceEstimator estimateZ125)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="yEst3_126" valueReference="531" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 126 samples after the input time (mm; ReferenceEstimator estimateZ126)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="yEst3_127" valueReference="532" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 127 samples after the input time (mm; ReferenceEstimator estimateZ127)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="yEst3_128" valueReference="533" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 128 samples after the input time (mm; ReferenceEstimator estimateZ128)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="yEst3_129" valueReference="534" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 129 samples after the input time (mm; ReferenceEstimator estimateZ129)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="yEst3_130" valueReference="535" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 130 samples after the input time (mm; ReferenceEstimator estimateZ130)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="yEst3_131" valueReference="536" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 131 samples after the input time (mm; ReferenceEstimator estimateZ131)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="yEst3_132" valueReference="537" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 132 samples after the input time (mm; ReferenceEstimator estimateZ132)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="yEst3_133" valueReference="538" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 133 samples after the input time (mm; ReferenceEstimator estimateZ133)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="yEst3_134" valueReference="539" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 134 samples after the input time (mm; ReferenceEstimator estimateZ134)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="yEst3_135" valueReference="540" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 135 samples after the input time (mm; ReferenceEstimator estimateZ135)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="yEst3_136" valueReference="541" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 136 samples after the input time (mm; ReferenceEstimator estimateZ136)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="yEst3_137" valueReference="542" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 137 samples after the input time (mm; ReferenceEstimator estimateZ137)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="yEst3_138" valueReference="543" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 138 samples after the input time (mm; ReferenceEstimator estimateZ138)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="yEst3_139" valueReference="544" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 139 samples after the input time (mm; ReferenceEstimator estimateZ139)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="yEst3_140" valueReference="545" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 140 samples after the input time (mm; ReferenceEstimator estimateZ140)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="yEst3_141" valueReference="546" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 141 samples after the input time (mm; ReferenceEstimator estimateZ141)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="yEst3_142" valueReference="547" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 142 samples after the input time (mm; ReferenceEstimator estimateZ142)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="yEst3_143" valueReference="548" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 143 samples after the input time (mm; ReferenceEstimator estimateZ143)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="yEst3_144" valueReference="549" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 144 samples after the input time (mm; ReferenceEstimator estimateZ144)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="yEst3_145" valueReference="550" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 145 samples after the input time (mm; ReferenceEstimator estimateZ145)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="yEst3_146" valueReference="551" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 146 samples after the input time (mm; ReferenceEstimator estimateZ146)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="yEst3_147" valueReference="552" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 147 samples after the input time (mm; ReferenceEstimator estimateZ147)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="yEst3_148" valueReference="553" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 148 samples after the input time (mm; ReferenceEstimator estimateZ148)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="yEst3_149" valueReference="554" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 149 samples after the input time (mm; ReferenceEstimator estimateZ149)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="yEst3_150" valueReference="555" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 150 samples after the input time (mm; ReferenceEstimator estimateZ150)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="yEst3_151" valueReference="556" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 151 samples after the input time (mm; ReferenceEstimator estimateZ151)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="yEst3_152" valueReference="557" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 152 samples after the input time (mm; ReferenceEstimator estimateZ152)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="yEst3_153" valueReference="558" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 153 samples after the input time (mm; ReferenceEstimator estimateZ153)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="yEst3_154" valueReference="559" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 154 samples after the input time (mm; ReferenceEstimator estimateZ154)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="yEst3_155" valueReference="560" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 155 samples after the input time (mm; ReferenceEstimator estimateZ155)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="yEst3_156" valueReference="561" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 156 samples after the input time (mm; ReferenceEstimator estimateZ156)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="yEst3_157" valueReference="562" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 157 samples after the input time (mm; ReferenceEstimator estimateZ157)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="yEst3_158" valueReference="563" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 158 samples after the input time (mm; ReferenceEstimator estimateZ158)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="yEst3_159" valueReference="564" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 159 samples after the input time (mm; ReferenceEstimator estimateZ159)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="yEst3_160" valueReference="565" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 160 samples after the input time (mm; ReferenceEstimator estimateZ160)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="yEst3_161" valueReference="566" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 161 samples after the input time (mm; ReferenceEstimator estimateZ161)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="yEst3_162" valueReference="567" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 162 samples after the input time (mm; ReferenceEstimator estimateZ162)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="yEst3_163" valueReference="568" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 163 samples after the input time (mm; ReferenceEstimator estimateZ163)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="yEst3_164" valueReference="569" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 164 samples after the input time (mm; ReferenceEstimator estimateZ164)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="yEst3_165" valueReference="570" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 165 samples after the input time (mm; ReferenceEstimator estimateZ165)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="yEst3_166" valueReference="571" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 166 samples after the input time (mm; ReferenceEstimator estimateZ166)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="yEst3_167" valueReference="572" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 167 samples after the input time (mm; ReferenceEstimator estimateZ167)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="yEst3_168" valueReference="573" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 168 samples after the input time (mm; ReferenceEstimator estimateZ168)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="yEst3_169" valueReference="574" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 169 samples after the input time (mm; ReferenceEstimator estimateZ169)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="yEst3_170" valueReference="575" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 170 samples after the input time (mm; ReferenceEstimator estimateZ170)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="yEst3_171" valueReference="576" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 171 samples after the input time (mm; ReferenceEstimator estimateZ171)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="yEst3_172" valueReference="577" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 172 samples after the input time (mm; ReferenceEstimator estimateZ172)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="yEst3_173" valueReference="578" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 173 samples after the input time (mm; ReferenceEstimator estimateZ173)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="yEst3_174" valueReference="579" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 174 samples after the input time (mm; ReferenceEstimator estimateZ174)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="yEst3_175" valueReference="580" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 175 samples after the input time (mm; ReferenceEstimator estimateZ175)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="yEst3_176" valueReference="581" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 176 samples after the input time (mm; ReferenceEstimator estimateZ176)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="yEst3_177" valueReference="582" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 177 samples after the input time (mm; ReferenceEstimator estimateZ177)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="yEst3_178" valueReference="583" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 178 samples after the input time (mm; ReferenceEstimator estimateZ178)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="yEst3_179" valueReference="584" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 179 samples after the input time (mm; ReferenceEstimator estimateZ179)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="yEst3_180" valueReference="585" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 180 samples after the input time (mm; ReferenceEstimator estimateZ180)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="yEst3_181" valueReference="586" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 181 samples after the input time (mm; ReferenceEstimator estimateZ181)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="yEst3_182" valueReference="587" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 182 samples after the input time (mm; ReferenceEstimator estimateZ182)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="yEst3_183" valueReference="588" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 183 samples after the input time (mm; ReferenceEstimator estimateZ183)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="yEst3_184" valueReference="589" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 184 samples after the input time (mm; ReferenceEstimator estimateZ184)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="yEst3_185" valueReference="590" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 185 samples after the input time (mm; ReferenceEstimator estimateZ185)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="yEst3_186" valueReference="591" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 186 samples after the input time (mm; ReferenceEstimator estimateZ186)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="yEst3_187" valueReference="592" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 187 samples after the input time (mm; ReferenceEstimator estimateZ187)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="yEst3_188" valueReference="593" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 188 samples after the input time (mm; ReferenceEstimator estimateZ188)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="yEst3_189" valueReference="594" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 189 samples after the input time (mm; ReferenceEstimator estimateZ189)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="yEst3_190" valueReference="595" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 190 samples after the input time (mm; ReferenceEstimator estimateZ190)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="yEst3_191" valueReference="596" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 191 samples after the input time (mm; ReferenceEstimator estimateZ191)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="yEst3_192" valueReference="597" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 192 samples after the input time (mm; ReferenceEstimator estimateZ192)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="yEst3_193" valueReference="598" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 193 samples after the input time (mm; ReferenceEstimator estimateZ193)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="yEst3_194" valueReference="599" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 194 samples after the input time (mm; ReferenceEstimator estimateZ194)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="yEst3_195" valueReference="600" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 195 samples after the input time (mm; ReferenceEstimator estimateZ195)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="yEst3_196" valueReference="601" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 196 samples after the input time (mm; ReferenceEstimator estimateZ196)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="yEst3_197" valueReference="602" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 197 samples after the input time (mm; ReferenceEstimator estimateZ197)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="yEst3_198" valueReference="603" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 198 samples after the input time (mm; ReferenceEstimator estimateZ198)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="yEst3_199" valueReference="604" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 199 samples after the input time (mm; ReferenceEstimator estimateZ199)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="yEst3_200" valueReference="605" causality="input" variability="continuous" description="Predicted heartbeat trajectory, axis 3, 200 samples after the input time (mm; ReferenceEstimator estimateZ200)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="breathing1" valueReference="606" causality="input" variability="continuous" description="Breathing component, axis 1 (mm; ReferenceEstimator breathingX), held over the horizon and added to the reference">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="breathing2" valueReference="607" causality="input" variability="continuous" description="Breathing component, axis 2 (mm; ReferenceEstimator breathingY), held over the horizon and added to the reference">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="breathing3" valueReference="608" causality="input" variability="continuous" description="Breathing component, axis 3 (mm; ReferenceEstimator breathingZ), held over the horizon and added to the reference">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="confidence" valueReference="609" causality="input" variability="continuous" description="Confidence of the reference (0-1; ReferenceEstimator or EcgDetector confidence): below confidenceThreshold the feedforward fades out">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="torque1" valueReference="610" causality="output" variability="continuous" initial="calculated" description="Joint torque for axis 1 (N.mm), saturated at torqueLimit1; connect to PhantomPlant torque1">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="torque2" valueReference="611" causality="output" variability="continuous" initial="calculated" description="Joint torque for axis 2 (N.mm), saturated at torqueLimit2; connect to PhantomPlant torque2">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="torque3" valueReference="612" causality="output" variability="continuous" initial="calculated" description="Joint torque for axis 3 (N.mm), saturated at torqueLimit3; connect to PhantomPlant torque3">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="torqueFeedback1" valueReference="613" causality="output" variability="continuous" initial="calculated" description="Feedback part of the torque, axis 1, before saturation (RHMPC: u_fb (4.57); pole placement: -K x; PD: all of it)">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="torqueFeedback2" valueReference="614" causality="output" variability="continuous" initial="calculated" description="Feedback part of the torque, axis 2, before saturation (RHMPC: u_fb (4.57); pole placement: -K x; PD: all of it)">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="torqueFeedback3" valueReference="615" causality="output" variability="continuous" initial="calculated" description="Feedback part of the torque, axis 3, before saturation (RHMPC: u_fb (4.57); pole placement: -K x; PD: all of it)">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="torqueFeedforward1" valueReference="616" causality="output" variability="continuous" initial="calculated" description="Feedforward part of the torque, axis 1, before saturation (RHMPC: u_ff (4.58); pole placement: N_bar y_des (A.18); PD: 0)">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="torqueFeedforward2" valueReference="617" causality="output" variability="continuous" initial="calculated" description="Feedforward part of the torque, axis 2, before saturation (RHMPC: u_ff (4.58); pole placement: N_bar y_des (A.18); PD: 0)">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="torqueFeedforward3" valueReference="618" causality="output" variability="continuous" initial="calculated" description="Feedforward part of the torque, axis 3, before saturation (RHMPC: u_ff (4.58); pole placement: N_bar y_des (A.18); PD: 0)">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="stateEstimate1_1" valueReference="619" causality="output" variability="continuous" initial="calculated" description="Observer state estimate 1 of axis 1 (A.3): the reduced model's state, states 1-2 the rigid body, 3-4 the kept mode">
      <Real/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="stateEstimate1_2" valueReference="620" causality="output" variability="continuous" initial="calculated" description="Observer state estimate 2 of axis 1 (A.3): the reduced model's state, states 1-2 the rigid body, 3-4 the kept mode">
      <Real/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="stateEstimate1_3" valueReference="621" causality="output" variability="continuous" initial="calculated" description="Observer state estimate 3 of axis 1 (A.3): the reduced model's state, states 1-2 the rigid body, 3-4 the kept mode">
      <Real/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="stateEstimate1_4" valueReference="622" causality="output" variability="continuous" initial="calculated" description="Observer state estimate 4 of axis 1 (A.3): the reduced model's state, states 1-2 the rigid body, 3-4 the kept mode">
      <Real/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="stateEstimate2_1" valueReference="623" causality="output" variability="continuous" initial="calculated" description="Observer state estimate 1 of axis 2 (A.3): the reduced model's state, states 1-2 the rigid body, 3-4 the kept mode">
      <Real/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="stateEstimate2_2" valueReference="624" causality="output" variability="continuous" initial="calculated" description="Observer state estimate 2 of axis 2 (A.3): the reduced model's state, states 1-2 the rigid body, 3-4 the kept mode">
      <Real/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="stateEstimate2_3" valueReference="625" causality="output" variability="continuous" initial="calculated" description="Observer state estimate 3 of axis 2 (A.3): the reduced model's state, states 1-2 the rigid body, 3-4 the kept mode">
      <Real/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="stateEstimate2_4" valueReference="626" causality="output" variability="continuous" initial="calculated" description="Observer state estimate 4 of axis 2 (A.3): the reduced model's state, states 1-2 the rigid body, 3-4 the kept mode">
      <Real/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="stateEstimate3_1" valueReference="627" causality="output" variability="continuous" initial="calculated" description="Observer state estimate 1 of axis 3 (A.3): the reduced model's state, states 1-2 the rigid body, 3-4 the kept mode">
      <Real/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="stateEstimate3_2" valueReference="628" causality="output" variability="continuous" initial="calculated" description="Observer state estimate 2 of axis 3 (A.3): the reduced model's state, states 1-2 the rigid body, 3-4 the kept mode">
      <Real/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="stateEstimate3_3" valueReference="629" causality="output" variability="continuous" initial="calculated" description="Observer state estimate 3 of axis 3 (A.3): the reduced model's state, states 1-2 the rigid body, 3-4 the kept mode">
      <Real/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="stateEstimate3_4" valueReference="630" causality="output" variability="continuous" initial="calculated" description="Observer state estimate 4 of axis 3 (A.3): the reduced model's state, states 1-2 the rigid body, 3-4 the kept mode">
      <Real/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="feedforwardWeight" valueReference="631" causality="output" variability="continuous" initial="calculated" description="Weight of the predicted reference in the reference tracked (1: tracking, 0: safe mode holding the measured position)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="sampleRate" valueReference="632" causality="parameter" variability="fixed" initial="exact" description="Control rate (Hz): one control step per sample (0.5 ms in chapter 5)">
      <Real unit="Hz" start="2000" min="100" max="20000"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="q1" valueReference="633" causality="parameter" variability="fixed" initial="exact" description="Q1 = q1 I, the weight on the state components the output does not see (4.12); 5e-16 in Table 5.1">
      <Real unit="1" start="5e-16" min="0" max="1e12"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="q2_1" valueReference="634" causality="parameter" variability="fixed" initial="exact" description="Q2 of axis 1, the weight on the tracking error (4.12); Table 5.1">
      <Real unit="1" start="50" min="0" max="1e12"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="q2_2" valueReference="635" causality="parameter" variability="fixed" initial="exact" description="Q2 of axis 2 (Table 5.1)">
      <Real unit="1" start="30" min="0" max="1e12"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="q2_3" valueReference="636" causality="parameter" variability="fixed" initial="exact" description="Q2 of axis 3 (Table 5.1)">
      <Real unit="1" start="30" min="0" max="1e12"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="r_1" valueReference="637" causality="parameter" variability="fixed" initial="exact" description="R of axis 1, the weight on the torque (4.6); Table 5.1">
      <Real unit="1" start="0.003" min="1e-12" max="1e12"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="r_2" valueReference="638" causality="parameter" variability="fixed" initial="exact" description="R of axis 2 (Table 5.1)">
      <Real unit="1" start="0.05" min="1e-12" max="1e12"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="r_3" valueReference="639" causality="parameter" variability="fixed" initial="exact" description="R of axis 3 (Table 5.1)">
      <Real unit="1" start="0.05" min="1e-12" max="1e12"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="observerPole1" valueReference="640" causality="parameter" variability="fixed" initial="exact" description="Observer pole 1 (A.3; the thesis chose 0.5-0.9; poles 0.5-0.8 destabilise axes 2 and 3 on the full plant)">
      <Real unit="1" start="0.8" min="-0.999" max="0.999"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="observerPole2" valueReference="641" causality="parameter" variability="fixed" initial="exact" description="Observer pole 2">
      <Real unit="1" start="0.85" min="-0.999" max="0.999"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="observerPole3" valueReference="642" causality="parameter" variability="fixed" initial="exact" description="Observer pole 3">
      <Real unit="1" start="0.9" min="-0.999" max="0.999"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="observerPole4" valueReference="643" causality="parameter" variability="fixed" initial="exact" description="Observer pole 4">
      <Real unit="1" start="0.9" min="-0.999" max="0.999"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="kp_1" valueReference="644" causality="parameter" variability="fixed" initial="exact" description="PD position gain, axis 1 (A.4): the rigid body c0/s^2 placed at 22 Hz with damping 0.35 (kp = w^2 / c0), tuned on synthetic heart motion seed 2 (closed loop 0.51 mm there; seed 1 held out): the loop loses stability near 26-28 Hz through the structural modes, and more damping (kd) destabilises it sooner">
      <Real unit="N.mm/mm" start="73.018" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="kp_2" valueReference="645" causality="parameter" variability="fixed" initial="exact" description="PD position gain, axis 2">
      <Real unit="N.mm/mm" start="46.007" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="kp_3" valueReference="646" causality="parameter" variability="fixed" initial="exact" description="PD position gain, axis 3">
      <Real unit="N.mm/mm" start="18.291" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="kd_1" valueReference="647" causality="parameter" variability="fixed" initial="exact" description="PD velocity gain, axis 1 (A.4): kd = 2 zeta w / c0">
      <Real unit="N.mm.s/mm" start="0.36976" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="kd_2" valueReference="648" causality="parameter" variability="fixed" initial="exact" description="PD velocity gain, axis 2">
      <Real unit="N.mm.s/mm" start="0.23298" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="kd_3" valueReference="649" causality="parameter" variability="fixed" initial="exact" description="PD velocity gain, axis 3">
      <Real unit="N.mm.s/mm" start="0.092626" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="ppFrequency" valueReference="650" causality="parameter" variability="fixed" initial="exact" description="Pole placement (A.8-A.19): natural frequency of the closed-loop rigid-body pole pair, s = -zeta w +- i w sqrt(1 - zeta^2), z = exp(s h). Tuned on synthetic seed 2 (10 s, exact reference): the error falls as the pair gets faster and less damped, 28 Hz is unstable; 24 Hz with damping 0.3 keeps a 15 % frequency margin and a damping a real arm tolerates">
      <Real unit="Hz" start="24" min="0.01" max="1000"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="ppDamping" valueReference="651" causality="parameter" variability="fixed" initial="exact" description="Pole placement: damping ratio of the rigid-body pair (1 or more: two real poles)">
      <Real unit="1" start="0.3" min="0.01" max="100"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="ppModeDamping" valueReference="652" causality="parameter" variability="fixed" initial="exact" description="Pole placement: damping ratio given to the resonance the reduced model keeps, at its own natural frequency (88.4, 30.8, 33.9 Hz on axes 1-3); moving it excites the modes the reduction left out">
      <Real unit="1" start="0.05" min="0.001" max="100"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="ppModeFrequency" valueReference="653" causality="parameter" variability="fixed" initial="exact" description="Pole placement: the resonance's closed-loop natural frequency as a multiple of its open-loop one (1 keeps it where it is)">
      <Real unit="1" start="1" min="0.01" max="100"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="torqueLimit1" valueReference="654" causality="parameter" variability="fixed" initial="exact" description="Torque saturation of axis 1 (N.mm; about 1.7 N.m peak at the joint, NOTES section 5)">
      <Real unit="N.mm" start="1700" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="torqueLimit2" valueReference="655" causality="parameter" variability="fixed" initial="exact" description="Torque saturation of axis 2 (N.mm)">
      <Real unit="N.mm" start="1400" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="torqueLimit3" valueReference="656" causality="parameter" variability="fixed" initial="exact" description="Torque saturation of axis 3 (N.mm)">
      <Real unit="N.mm" start="1400" min="0" max="1e9"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="confidenceThreshold" valueReference="657" causality="parameter" variability="fixed" initial="exact" description="Below this confidence, or while irregular, the feedforward fades out (section 3.2)">
      <Real unit="1" start="0.5" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="fadeTime" valueReference="658" causality="parameter" variability="fixed" initial="exact" description="Time for the feedforward to fade fully out or back in (s)">
      <Real unit="s" start="0.05" min="1e-6" max="100"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="mode" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="0 rhmpc: receding-horizon MPC (4.53)-(4.59); 1 pd: position plus derivative with the observer's velocity (A.4)-(A.7); 2 pole_placement: Ackermann with steady-state feedforward (A.8)-(A.19)">
      <Integer start="0" min="0" max="2"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="horizon" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="RHMPC horizon T (samples; 50 = 25 ms in chapter 5); at most 199, the reference inputs reaching one sample further">
      <Integer start="50" min="1" max="199"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="modeInForce" valueReference="2" causality="output" variability="discrete" initial="calculated" description="The mode computing the torque (as mode), or 3 while the safe mode holds the measured position (feedforwardWeight 0)">
      <Integer/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="irregular" valueReference="0" causality="input" variability="discrete" description="EcgDetector irregular: while true the feedforward fades out">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="thesisTerminal" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="RHMPC terminal condition M[T] = 0 as in the thesis; false (default): M[T] = -Q L y_est[T], consistent with S[T] = Q">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="safeMode" valueReference="2" causality="output" variability="discrete" initial="calculated" description="True while the feedforward is faded fully out">
      <Boolean/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="torqueCompensation1" valueReference="659" causality="output" variability="continuous" initial="calculated" description="Rigid-body compensation part of the torque (gravity, Coriolis, friction), axis 1: (C(q,q&apos;)q&apos; + N(q) + friction) / kappa_1 of eq. 5.1 at the joint angles of the measured position (0 unless rigidBodyCompensation)">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="torqueCompensation2" valueReference="660" causality="output" variability="continuous" initial="calculated" description="Rigid-body compensation part of the torque (gravity, Coriolis, friction), axis 2: (C(q,q&apos;)q&apos; + N(q) + friction) / kappa_2 of eq. 5.1 at the joint angles of the measured position (0 unless rigidBodyCompensation)">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="torqueCompensation3" valueReference="661" causality="output" variability="continuous" initial="calculated" description="Rigid-body compensation part of the torque (gravity, Coriolis, friction), axis 3: (C(q,q&apos;)q&apos; + N(q) + friction) / kappa_3 of eq. 5.1 at the joint angles of the measured position (0 unless rigidBodyCompensation)">
      <Real unit="N.mm"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="rigidBodyCompensation" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="Add the rigid-body terms of eq. 5.1 for PhantomPlant's rigid_body mode (the bare published arm, torqueUnit identified): C(q,q&apos;)q&apos; + gravity N(q) at the joint angles of the measured position, and Coulomb friction frictionCompensation_i tanh(v_ref / frictionVelocity); the observer sees the torque without them">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="frictionCompensation1" valueReference="662" causality="parameter" variability="fixed" initial="exact" description="Coulomb friction level the compensation assumes at joint 1 (joint torque; PhantomPlant's coulombFriction1 default)">
      <Real unit="N.mm" start="10" min="0" max="1000"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="frictionCompensation2" valueReference="663" causality="parameter" variability="fixed" initial="exact" description="Coulomb friction level the compensation assumes at joint 2 (joint torque; PhantomPlant's coulombFriction2 default)">
      <Real unit="N.mm" start="10" min="0" max="1000"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="frictionCompensation3" valueReference="664" causality="parameter" variability="fixed" initial="exact" description="Coulomb friction level the compensation assumes at joint 3 (joint torque; PhantomPlant's coulombFriction3 default)">
      <Real unit="N.mm" start="10" min="0" max="1000"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="frictionVelocity" valueReference="665" causality="parameter" variability="fixed" initial="exact" description="Velocity band of the friction compensation's sign, tanh(v_ref / frictionVelocity)">
      <Real unit="mm/s" start="1" min="1e-06" max="1000"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="heartPosition1" valueReference="666" causality="input" variability="continuous" description="Measured heart position along axis 1 (mm; ReferenceEstimator filteredX): what the safe mode tracks by feedback alone when safeFollowsHeart is on">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="heartPosition2" valueReference="667" causality="input" variability="continuous" description="Measured heart position along axis 2 (mm; ReferenceEstimator filteredY): what the safe mode tracks by feedback alone when safeFollowsHeart is on">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="heartPosition3" valueReference="668" causality="input" variability="continuous" description="Measured heart position along axis 3 (mm; ReferenceEstimator filteredZ): what the safe mode tracks by feedback alone when safeFollowsHeart is on">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="safeFollowsHeart" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="In the safe mode, track the measured heart position (heartPosition1..3) by feedback alone, the predicted feedforward faded out (3.2: the confidence turns off the feedforward component); off: hold the end effector where it is (safe with the heart inputs unconnected)">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="sensorFault" valueReference="5" causality="input" variability="discrete" description="The heart position measurement is saturated or invalid (e.g. the whisker sensor out of range): the feedforward off at once (no fade), the safe mode as safeFollowsHeart says">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="disturbanceObserver" valueReference="6" causality="parameter" variability="fixed" initial="exact" description="RHMPC (ours, beyond the thesis): the observer also estimates a constant input disturbance d (a torque the model does not know: a payload's weight) and the control applies u - d_hat (offset-free tracking); off: the observer of A.3">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="disturbancePole" valueReference="669" causality="parameter" variability="fixed" initial="exact" description="Pole of the disturbance estimate's error dynamics (with disturbanceObserver; the other four are observerPole1..4)">
      <Real unit="1" start="0.995" min="-0.999" max="0.999"/>
    </ScalarVariable>
    <ScalarVariable name="pdFrequency" valueReference="670" causality="parameter" variability="fixed" initial="exact" description="PD (A.4): above 0, place every axis's rigid body c0/s^2 at this closed-loop natural frequency with damping pdDamping (kp = w^2 / c0, kd = 2 zeta w / c0, c0 the axis's reduced-model gain), in place of kp_i and kd_i; 0: kp_i and kd_i as given">
      <Real unit="Hz" start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="pdDamping" valueReference="671" causality="parameter" variability="fixed" initial="exact" description="PD with pdFrequency above 0: the damping ratio zeta of the placed rigid body">
      <Real unit="1" start="0.35" min="0" max="100"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="662" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="662" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
