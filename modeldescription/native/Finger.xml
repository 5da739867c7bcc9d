<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Finger" guid="{73886f0c-fbaf-5b64-9593-7f0cf45546b4}" generationTool="finger-fmu 0.1.0 (native C)" variableNamingConvention="structured" description="Three-joint prosthetic finger actuated by the remaining natural finger through string-tube (Bowden cable) mechanisms: multibond graph of two 3-link chains with compliant joints" author="finger-fmu" license="MIT" version="0.1.0">
  <CoSimulation needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="Finger" canNotUseMemoryManagementFunctions="true">
    <SourceFiles>
      <File name="fmi2_layer.c" />
      <File name="fl_text.c" />
      <File name="finger_model.c" />
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit />
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1" />
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1" />
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1" />
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2" />
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3" />
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1" />
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2" />
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1" />
      <DisplayUnit name="deg" factor="57.29577951308232" />
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1" />
      <DisplayUnit name="deg/s" factor="57.29577951308232" />
    </Unit>
    <Unit name="s">
      <BaseUnit s="1" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Log messages with fmi2Warning status." />
    <Category name="logStatusDiscard" description="Log messages with fmi2Discard status." />
    <Category name="logStatusError" description="Log messages with fmi2Error status." />
    <Category name="logStatusFatal" description="Log messages with fmi2Fatal status." />
    <Category name="logAll" description="Log all messages." />
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="5.0" stepSize="0.001" />
  <ModelVariables>
    <ScalarVariable name="M_A[1]" valueReference="0" description="mass of active link i (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.05" unit="kg" />
    </ScalarVariable>
    <ScalarVariable name="M_A[2]" valueReference="1" description="mass of active link i (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0375" unit="kg" />
    </ScalarVariable>
    <ScalarVariable name="M_A[3]" valueReference="2" description="mass of active link i (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0281" unit="kg" />
    </ScalarVariable>
    <ScalarVariable name="l_x_A[1]" valueReference="3" description="length of active link i along its x axis, proximal to distal joint (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.05" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="l_x_A[2]" valueReference="4" description="length of active link i along its x axis, proximal to distal joint (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0375" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="l_x_A[3]" valueReference="5" description="length of active link i along its x axis, proximal to distal joint (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0375" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="t_y_A[1]" valueReference="6" description="thickness of active link i along y (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="t_y_A[2]" valueReference="7" description="thickness of active link i along y (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="t_y_A[3]" valueReference="8" description="thickness of active link i along y (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="t_z_A[1]" valueReference="9" description="thickness of active link i along z (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="t_z_A[2]" valueReference="10" description="thickness of active link i along z (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="t_z_A[3]" valueReference="11" description="thickness of active link i along z (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="K_t_A[1]" valueReference="12" description="translational coupling stiffness of active joint i, each inertial axis (Table 2)" causality="parameter" variability="fixed">
      <Real start="10000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable name="K_t_A[2]" valueReference="13" description="translational coupling stiffness of active joint i, each inertial axis (Table 2)" causality="parameter" variability="fixed">
      <Real start="10000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable name="K_t_A[3]" valueReference="14" description="translational coupling stiffness of active joint i, each inertial axis (Table 2)" causality="parameter" variability="fixed">
      <Real start="10000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable name="R_t_A[1]" valueReference="15" description="translational coupling damping of active joint i, each inertial axis (Table 2)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable name="R_t_A[2]" valueReference="16" description="translational coupling damping of active joint i, each inertial axis (Table 2)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable name="R_t_A[3]" valueReference="17" description="translational coupling damping of active joint i, each inertial axis (Table 2)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable name="k_r_A[1,1]" valueReference="18" description="rotational coupling stiffness of active joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable name="k_r_A[1,2]" valueReference="19" description="rotational coupling stiffness of active joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable name="k_r_A[2,1]" valueReference="20" description="rotational coupling stiffness of active joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable name="k_r_A[2,2]" valueReference="21" description="rotational coupling stiffness of active joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable name="k_r_A[3,1]" valueReference="22" description="rotational coupling stiffness of active joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable name="k_r_A[3,2]" valueReference="23" description="rotational coupling stiffness of active joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable name="R_r_A[1,1]" valueReference="24" description="rotational coupling damping of active joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable name="R_r_A[1,2]" valueReference="25" description="rotational coupling damping of active joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable name="R_r_A[2,1]" valueReference="26" description="rotational coupling damping of active joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable name="R_r_A[2,2]" valueReference="27" description="rotational coupling damping of active joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable name="R_r_A[3,1]" valueReference="28" description="rotational coupling damping of active joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable name="R_r_A[3,2]" valueReference="29" description="rotational coupling damping of active joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable name="r_pulley_A[1,1]" valueReference="30" description="radius of the pulley of string j on active joint i (sec. 3.1.1)" causality="parameter" variability="fixed">
      <Real start="0.005" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_pulley_A[1,2]" valueReference="31" description="radius of the pulley of string j on active joint i (sec. 3.1.1)" causality="parameter" variability="fixed">
      <Real start="0.005" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_pulley_A[2,1]" valueReference="32" description="radius of the pulley of string j on active joint i (sec. 3.1.1)" causality="parameter" variability="fixed">
      <Real start="0.005" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_pulley_A[2,2]" valueReference="33" description="radius of the pulley of string j on active joint i (sec. 3.1.1)" causality="parameter" variability="fixed">
      <Real start="0.005" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_pulley_A[3,1]" valueReference="34" description="radius of the pulley of string j on active joint i (sec. 3.1.1)" causality="parameter" variability="fixed">
      <Real start="0.005" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_pulley_A[3,2]" valueReference="35" description="radius of the pulley of string j on active joint i (sec. 3.1.1)" causality="parameter" variability="fixed">
      <Real start="0.005" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="M_P[1]" valueReference="36" description="mass of passive link i (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.05" unit="kg" />
    </ScalarVariable>
    <ScalarVariable name="M_P[2]" valueReference="37" description="mass of passive link i (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0375" unit="kg" />
    </ScalarVariable>
    <ScalarVariable name="M_P[3]" valueReference="38" description="mass of passive link i (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0281" unit="kg" />
    </ScalarVariable>
    <ScalarVariable name="l_x_P[1]" valueReference="39" description="length of passive link i along its x axis, proximal to distal joint (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.05" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="l_x_P[2]" valueReference="40" description="length of passive link i along its x axis, proximal to distal joint (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0375" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="l_x_P[3]" valueReference="41" description="length of passive link i along its x axis, proximal to distal joint (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0375" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="t_y_P[1]" valueReference="42" description="thickness of passive link i along y (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="t_y_P[2]" valueReference="43" description="thickness of passive link i along y (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="t_y_P[3]" valueReference="44" description="thickness of passive link i along y (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="t_z_P[1]" valueReference="45" description="thickness of passive link i along z (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="t_z_P[2]" valueReference="46" description="thickness of passive link i along z (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="t_z_P[3]" valueReference="47" description="thickness of passive link i along z (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="K_t_P[1]" valueReference="48" description="translational coupling stiffness of passive joint i, each inertial axis (Table 2)" causality="parameter" variability="fixed">
      <Real start="10000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable name="K_t_P[2]" valueReference="49" description="translational coupling stiffness of passive joint i, each inertial axis (Table 2)" causality="parameter" variability="fixed">
      <Real start="10000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable name="K_t_P[3]" valueReference="50" description="translational coupling stiffness of passive joint i, each inertial axis (Table 2)" causality="parameter" variability="fixed">
      <Real start="10000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable name="R_t_P[1]" valueReference="51" description="translational coupling damping of passive joint i, each inertial axis (Table 2)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable name="R_t_P[2]" valueReference="52" description="translational coupling damping of passive joint i, each inertial axis (Table 2)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable name="R_t_P[3]" valueReference="53" description="translational coupling damping of passive joint i, each inertial axis (Table 2)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable name="k_r_P[1,1]" valueReference="54" description="rotational coupling stiffness of passive joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable name="k_r_P[1,2]" valueReference="55" description="rotational coupling stiffness of passive joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable name="k_r_P[2,1]" valueReference="56" description="rotational coupling stiffness of passive joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable name="k_r_P[2,2]" valueReference="57" description="rotational coupling stiffness of passive joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable name="k_r_P[3,1]" valueReference="58" description="rotational coupling stiffness of passive joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable name="k_r_P[3,2]" valueReference="59" description="rotational coupling stiffness of passive joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable name="R_r_P[1,1]" valueReference="60" description="rotational coupling damping of passive joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable name="R_r_P[1,2]" valueReference="61" description="rotational coupling damping of passive joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable name="R_r_P[2,1]" valueReference="62" description="rotational coupling damping of passive joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable name="R_r_P[2,2]" valueReference="63" description="rotational coupling damping of passive joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable name="R_r_P[3,1]" valueReference="64" description="rotational coupling damping of passive joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable name="R_r_P[3,2]" valueReference="65" description="rotational coupling damping of passive joint i about its x (k=1), y (k=2) axis (Table 3)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable name="r_pulley_P[1,1]" valueReference="66" description="radius of the pulley of string j on passive joint i (sec. 3.1.1)" causality="parameter" variability="fixed">
      <Real start="0.005" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_pulley_P[1,2]" valueReference="67" description="radius of the pulley of string j on passive joint i (sec. 3.1.1)" causality="parameter" variability="fixed">
      <Real start="0.005" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_pulley_P[2,1]" valueReference="68" description="radius of the pulley of string j on passive joint i (sec. 3.1.1)" causality="parameter" variability="fixed">
      <Real start="0.005" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_pulley_P[2,2]" valueReference="69" description="radius of the pulley of string j on passive joint i (sec. 3.1.1)" causality="parameter" variability="fixed">
      <Real start="0.005" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_pulley_P[3,1]" valueReference="70" description="radius of the pulley of string j on passive joint i (sec. 3.1.1)" causality="parameter" variability="fixed">
      <Real start="0.005" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_pulley_P[3,2]" valueReference="71" description="radius of the pulley of string j on passive joint i (sec. 3.1.1)" causality="parameter" variability="fixed">
      <Real start="0.005" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="K_S[1,1]" valueReference="72" description="stiffness of string j of joint pair i (C:K_S)" causality="parameter" variability="fixed">
      <Real start="10000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable name="K_S[1,2]" valueReference="73" description="stiffness of string j of joint pair i (C:K_S)" causality="parameter" variability="fixed">
      <Real start="10000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable name="K_S[2,1]" valueReference="74" description="stiffness of string j of joint pair i (C:K_S)" causality="parameter" variability="fixed">
      <Real start="10000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable name="K_S[2,2]" valueReference="75" description="stiffness of string j of joint pair i (C:K_S)" causality="parameter" variability="fixed">
      <Real start="10000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable name="K_S[3,1]" valueReference="76" description="stiffness of string j of joint pair i (C:K_S)" causality="parameter" variability="fixed">
      <Real start="10000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable name="K_S[3,2]" valueReference="77" description="stiffness of string j of joint pair i (C:K_S)" causality="parameter" variability="fixed">
      <Real start="10000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable name="R_S[1,1]" valueReference="78" description="damping of string j of joint pair i (R:R_S)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable name="R_S[1,2]" valueReference="79" description="damping of string j of joint pair i (R:R_S)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable name="R_S[2,1]" valueReference="80" description="damping of string j of joint pair i (R:R_S)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable name="R_S[2,2]" valueReference="81" description="damping of string j of joint pair i (R:R_S)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable name="R_S[3,1]" valueReference="82" description="damping of string j of joint pair i (R:R_S)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable name="R_S[3,2]" valueReference="83" description="damping of string j of joint pair i (R:R_S)" causality="parameter" variability="fixed">
      <Real start="20" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable name="like[1]" valueReference="84" description="configuration of joint pair i: true = like (same sense), false = unlike (opposite sense)" causality="parameter" variability="fixed">
      <Boolean start="false" />
    </ScalarVariable>
    <ScalarVariable name="like[2]" valueReference="85" description="configuration of joint pair i: true = like (same sense), false = unlike (opposite sense)" causality="parameter" variability="fixed">
      <Boolean start="false" />
    </ScalarVariable>
    <ScalarVariable name="like[3]" valueReference="86" description="configuration of joint pair i: true = like (same sense), false = unlike (opposite sense)" causality="parameter" variability="fixed">
      <Boolean start="false" />
    </ScalarVariable>
    <ScalarVariable name="theta0_A[1]" valueReference="87" description="initial angle of active joint i, relative to the previous link (joint 1: to the base x axis); the strings are at rest length here" causality="parameter" variability="fixed">
      <Real start="1.0471975511965976" unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="theta0_A[2]" valueReference="88" description="initial angle of active joint i, relative to the previous link (joint 1: to the base x axis); the strings are at rest length here" causality="parameter" variability="fixed">
      <Real start="0.5235987755982988" unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="theta0_A[3]" valueReference="89" description="initial angle of active joint i, relative to the previous link (joint 1: to the base x axis); the strings are at rest length here" causality="parameter" variability="fixed">
      <Real start="0.5235987755982988" unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="theta0_P[1]" valueReference="90" description="initial angle of passive joint i, relative to the previous link (joint 1: to the base x axis); the strings are at rest length here" causality="parameter" variability="fixed">
      <Real start="-1.0471975511965976" unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="theta0_P[2]" valueReference="91" description="initial angle of passive joint i, relative to the previous link (joint 1: to the base x axis); the strings are at rest length here" causality="parameter" variability="fixed">
      <Real start="-0.5235987755982988" unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="theta0_P[3]" valueReference="92" description="initial angle of passive joint i, relative to the previous link (joint 1: to the base x axis); the strings are at rest length here" causality="parameter" variability="fixed">
      <Real start="-0.5235987755982988" unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="r_base_A[1]" valueReference="93" description="position of active joint 1 (the base), inertial frame" causality="parameter" variability="fixed">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_base_A[2]" valueReference="94" description="position of active joint 1 (the base), inertial frame" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_base_A[3]" valueReference="95" description="position of active joint 1 (the base), inertial frame" causality="parameter" variability="fixed">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_base_P[1]" valueReference="96" description="position of passive joint 1 (the base), inertial frame" causality="parameter" variability="fixed">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_base_P[2]" valueReference="97" description="position of passive joint 1 (the base), inertial frame" causality="parameter" variability="fixed">
      <Real start="-0.01" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_base_P[3]" valueReference="98" description="position of passive joint 1 (the base), inertial frame" causality="parameter" variability="fixed">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable name="g[1]" valueReference="99" description="gravitational acceleration, inertial frame" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable name="g[2]" valueReference="100" description="gravitational acceleration, inertial frame" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable name="g[3]" valueReference="101" description="gravitational acceleration, inertial frame" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable name="rtol" valueReference="102" description="relative tolerance of the integrator: adds rtol |v| to the tolerance of every velocity and angular velocity (angles and positions have none: their zero is arbitrary)" causality="parameter" variability="fixed">
      <Real start="1e-06" unit="1" />
    </ScalarVariable>
    <ScalarVariable name="atol" valueReference="103" description="absolute tolerance of one integrator step, per kind of state: atol rad in the joint angles and link orientations, atol x 0.01 m in positions, atol / 1 ms in angular velocities (rad/s), atol x 0.01 m / 1 ms in velocities; Newton iterations stop at 3 % of it, with 10 s in place of 1 ms" causality="parameter" variability="fixed">
      <Real start="1e-08" unit="1" />
    </ScalarVariable>
    <ScalarVariable name="h_max" valueReference="104" description="largest internal integrator step" causality="parameter" variability="fixed">
      <Real start="0.01" unit="s" />
    </ScalarVariable>
    <ScalarVariable name="I_A[1,1]" valueReference="105" description="principal moment of inertia of active link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_A[1,2]" valueReference="106" description="principal moment of inertia of active link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_A[1,3]" valueReference="107" description="principal moment of inertia of active link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_A[2,1]" valueReference="108" description="principal moment of inertia of active link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_A[2,2]" valueReference="109" description="principal moment of inertia of active link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_A[2,3]" valueReference="110" description="principal moment of inertia of active link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_A[3,1]" valueReference="111" description="principal moment of inertia of active link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_A[3,2]" valueReference="112" description="principal moment of inertia of active link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_A[3,3]" valueReference="113" description="principal moment of inertia of active link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_P[1,1]" valueReference="114" description="principal moment of inertia of passive link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_P[1,2]" valueReference="115" description="principal moment of inertia of passive link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_P[1,3]" valueReference="116" description="principal moment of inertia of passive link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_P[2,1]" valueReference="117" description="principal moment of inertia of passive link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_P[2,2]" valueReference="118" description="principal moment of inertia of passive link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_P[2,3]" valueReference="119" description="principal moment of inertia of passive link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_P[3,1]" valueReference="120" description="principal moment of inertia of passive link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_P[3,2]" valueReference="121" description="principal moment of inertia of passive link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="I_P[3,3]" valueReference="122" description="principal moment of inertia of passive link i about its body axis k through the centre of mass (Table 1)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable name="tau_A[1]" valueReference="123" description="torque applied by the natural finger about active joint i (+z: flexes the joint)" causality="input" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau_A[2]" valueReference="124" description="torque applied by the natural finger about active joint i (+z: flexes the joint)" causality="input" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau_A[3]" valueReference="125" description="torque applied by the natural finger about active joint i (+z: flexes the joint)" causality="input" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="F_tip[1]" valueReference="126" description="external force on the distal end of passive link 3 (grasp load), component k, inertial frame" causality="input" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_tip[2]" valueReference="127" description="external force on the distal end of passive link 3 (grasp load), component k, inertial frame" causality="input" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_tip[3]" valueReference="128" description="external force on the distal end of passive link 3 (grasp load), component k, inertial frame" causality="input" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable name="theta_A[1]" valueReference="129" description="angle of active joint i (Denavit-Hartenberg, relative to the previous link; joint 1 to the base x axis), continuous" causality="output" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="theta_A[2]" valueReference="130" description="angle of active joint i (Denavit-Hartenberg, relative to the previous link; joint 1 to the base x axis), continuous" causality="output" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="theta_A[3]" valueReference="131" description="angle of active joint i (Denavit-Hartenberg, relative to the previous link; joint 1 to the base x axis), continuous" causality="output" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="theta_P[1]" valueReference="132" description="angle of passive joint i, as theta_A" causality="output" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="theta_P[2]" valueReference="133" description="angle of passive joint i, as theta_A" causality="output" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="theta_P[3]" valueReference="134" description="angle of passive joint i, as theta_A" causality="output" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="dtheta_A[1]" valueReference="135" description="rate of active joint i" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="dtheta_A[2]" valueReference="136" description="rate of active joint i" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="dtheta_A[3]" valueReference="137" description="rate of active joint i" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="dtheta_P[1]" valueReference="138" description="rate of passive joint i" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="dtheta_P[2]" valueReference="139" description="rate of passive joint i" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="dtheta_P[3]" valueReference="140" description="rate of passive joint i" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="r_A[1,1]" valueReference="141" description="centre of mass of active link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_A[1,2]" valueReference="142" description="centre of mass of active link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_A[1,3]" valueReference="143" description="centre of mass of active link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_A[2,1]" valueReference="144" description="centre of mass of active link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_A[2,2]" valueReference="145" description="centre of mass of active link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_A[2,3]" valueReference="146" description="centre of mass of active link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_A[3,1]" valueReference="147" description="centre of mass of active link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_A[3,2]" valueReference="148" description="centre of mass of active link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_A[3,3]" valueReference="149" description="centre of mass of active link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_P[1,1]" valueReference="150" description="centre of mass of passive link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_P[1,2]" valueReference="151" description="centre of mass of passive link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_P[1,3]" valueReference="152" description="centre of mass of passive link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_P[2,1]" valueReference="153" description="centre of mass of passive link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_P[2,2]" valueReference="154" description="centre of mass of passive link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_P[2,3]" valueReference="155" description="centre of mass of passive link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_P[3,1]" valueReference="156" description="centre of mass of passive link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_P[3,2]" valueReference="157" description="centre of mass of passive link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="r_P[3,3]" valueReference="158" description="centre of mass of passive link i (1 = proximal), component k, inertial frame" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="rot_A[1,1]" valueReference="159" description="orientation of active link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_A[1,2]" valueReference="160" description="orientation of active link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_A[1,3]" valueReference="161" description="orientation of active link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_A[1,4]" valueReference="162" description="orientation of active link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="rot_A[2,1]" valueReference="163" description="orientation of active link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_A[2,2]" valueReference="164" description="orientation of active link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_A[2,3]" valueReference="165" description="orientation of active link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_A[2,4]" valueReference="166" description="orientation of active link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="rot_A[3,1]" valueReference="167" description="orientation of active link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_A[3,2]" valueReference="168" description="orientation of active link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_A[3,3]" valueReference="169" description="orientation of active link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_A[3,4]" valueReference="170" description="orientation of active link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="rot_P[1,1]" valueReference="171" description="orientation of passive link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_P[1,2]" valueReference="172" description="orientation of passive link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_P[1,3]" valueReference="173" description="orientation of passive link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_P[1,4]" valueReference="174" description="orientation of passive link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="rot_P[2,1]" valueReference="175" description="orientation of passive link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_P[2,2]" valueReference="176" description="orientation of passive link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_P[2,3]" valueReference="177" description="orientation of passive link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_P[2,4]" valueReference="178" description="orientation of passive link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="rot_P[3,1]" valueReference="179" description="orientation of passive link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_P[3,2]" valueReference="180" description="orientation of passive link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_P[3,3]" valueReference="181" description="orientation of passive link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="rot_P[3,4]" valueReference="182" description="orientation of passive link i (1 = proximal) as VRML/X3D rotation: unit axis (k = 1..3, inertial frame) and angle (k = 4, rad, in [0, pi])" causality="output" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable name="v_A[1,1]" valueReference="183" description="velocity of the centre of mass of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_A[1,2]" valueReference="184" description="velocity of the centre of mass of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_A[1,3]" valueReference="185" description="velocity of the centre of mass of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_A[2,1]" valueReference="186" description="velocity of the centre of mass of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_A[2,2]" valueReference="187" description="velocity of the centre of mass of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_A[2,3]" valueReference="188" description="velocity of the centre of mass of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_A[3,1]" valueReference="189" description="velocity of the centre of mass of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_A[3,2]" valueReference="190" description="velocity of the centre of mass of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_A[3,3]" valueReference="191" description="velocity of the centre of mass of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_P[1,1]" valueReference="192" description="velocity of the centre of mass of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_P[1,2]" valueReference="193" description="velocity of the centre of mass of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_P[1,3]" valueReference="194" description="velocity of the centre of mass of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_P[2,1]" valueReference="195" description="velocity of the centre of mass of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_P[2,2]" valueReference="196" description="velocity of the centre of mass of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_P[2,3]" valueReference="197" description="velocity of the centre of mass of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_P[3,1]" valueReference="198" description="velocity of the centre of mass of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_P[3,2]" valueReference="199" description="velocity of the centre of mass of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="v_P[3,3]" valueReference="200" description="velocity of the centre of mass of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_A[1,1]" valueReference="201" description="angular velocity of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_A[1,2]" valueReference="202" description="angular velocity of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_A[1,3]" valueReference="203" description="angular velocity of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_A[2,1]" valueReference="204" description="angular velocity of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_A[2,2]" valueReference="205" description="angular velocity of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_A[2,3]" valueReference="206" description="angular velocity of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_A[3,1]" valueReference="207" description="angular velocity of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_A[3,2]" valueReference="208" description="angular velocity of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_A[3,3]" valueReference="209" description="angular velocity of active link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_P[1,1]" valueReference="210" description="angular velocity of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_P[1,2]" valueReference="211" description="angular velocity of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_P[1,3]" valueReference="212" description="angular velocity of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_P[2,1]" valueReference="213" description="angular velocity of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_P[2,2]" valueReference="214" description="angular velocity of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_P[2,3]" valueReference="215" description="angular velocity of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_P[3,1]" valueReference="216" description="angular velocity of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_P[3,2]" valueReference="217" description="angular velocity of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="omega_P[3,3]" valueReference="218" description="angular velocity of passive link i (1 = proximal), inertial frame" causality="output" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable name="e_S[1,1]" valueReference="219" description="extension of string j of joint pair i (0 at the initial angles)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="e_S[1,2]" valueReference="220" description="extension of string j of joint pair i (0 at the initial angles)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="e_S[2,1]" valueReference="221" description="extension of string j of joint pair i (0 at the initial angles)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="e_S[2,2]" valueReference="222" description="extension of string j of joint pair i (0 at the initial angles)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="e_S[3,1]" valueReference="223" description="extension of string j of joint pair i (0 at the initial angles)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="e_S[3,2]" valueReference="224" description="extension of string j of joint pair i (0 at the initial angles)" causality="output" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable name="F_S[1,1]" valueReference="225" description="tension of string j of joint pair i, K_S e + R_S de/dt" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_S[1,2]" valueReference="226" description="tension of string j of joint pair i, K_S e + R_S de/dt" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_S[2,1]" valueReference="227" description="tension of string j of joint pair i, K_S e + R_S de/dt" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_S[2,2]" valueReference="228" description="tension of string j of joint pair i, K_S e + R_S de/dt" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_S[3,1]" valueReference="229" description="tension of string j of joint pair i, K_S e + R_S de/dt" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_S[3,2]" valueReference="230" description="tension of string j of joint pair i, K_S e + R_S de/dt" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_A[1,1]" valueReference="231" description="force of the translational coupling of active joint i on link i (reaction from the previous link or the base), inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_A[1,2]" valueReference="232" description="force of the translational coupling of active joint i on link i (reaction from the previous link or the base), inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_A[1,3]" valueReference="233" description="force of the translational coupling of active joint i on link i (reaction from the previous link or the base), inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_A[2,1]" valueReference="234" description="force of the translational coupling of active joint i on link i (reaction from the previous link or the base), inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_A[2,2]" valueReference="235" description="force of the translational coupling of active joint i on link i (reaction from the previous link or the base), inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_A[2,3]" valueReference="236" description="force of the translational coupling of active joint i on link i (reaction from the previous link or the base), inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_A[3,1]" valueReference="237" description="force of the translational coupling of active joint i on link i (reaction from the previous link or the base), inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_A[3,2]" valueReference="238" description="force of the translational coupling of active joint i on link i (reaction from the previous link or the base), inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_A[3,3]" valueReference="239" description="force of the translational coupling of active joint i on link i (reaction from the previous link or the base), inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_P[1,1]" valueReference="240" description="force of the translational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_P[1,2]" valueReference="241" description="force of the translational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_P[1,3]" valueReference="242" description="force of the translational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_P[2,1]" valueReference="243" description="force of the translational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_P[2,2]" valueReference="244" description="force of the translational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_P[2,3]" valueReference="245" description="force of the translational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_P[3,1]" valueReference="246" description="force of the translational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_P[3,2]" valueReference="247" description="force of the translational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="F_J_P[3,3]" valueReference="248" description="force of the translational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable name="T_J_A[1,1]" valueReference="249" description="torque of the rotational coupling of active joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_A[1,2]" valueReference="250" description="torque of the rotational coupling of active joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_A[1,3]" valueReference="251" description="torque of the rotational coupling of active joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_A[2,1]" valueReference="252" description="torque of the rotational coupling of active joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_A[2,2]" valueReference="253" description="torque of the rotational coupling of active joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_A[2,3]" valueReference="254" description="torque of the rotational coupling of active joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_A[3,1]" valueReference="255" description="torque of the rotational coupling of active joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_A[3,2]" valueReference="256" description="torque of the rotational coupling of active joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_A[3,3]" valueReference="257" description="torque of the rotational coupling of active joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_P[1,1]" valueReference="258" description="torque of the rotational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_P[1,2]" valueReference="259" description="torque of the rotational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_P[1,3]" valueReference="260" description="torque of the rotational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_P[2,1]" valueReference="261" description="torque of the rotational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_P[2,2]" valueReference="262" description="torque of the rotational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_P[2,3]" valueReference="263" description="torque of the rotational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_P[3,1]" valueReference="264" description="torque of the rotational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_P[3,2]" valueReference="265" description="torque of the rotational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="T_J_P[3,3]" valueReference="266" description="torque of the rotational coupling of passive joint i on link i, inertial frame" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau_S_A[1]" valueReference="267" description="torque of the string-tubes about active joint i on link i" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau_S_A[2]" valueReference="268" description="torque of the string-tubes about active joint i on link i" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau_S_A[3]" valueReference="269" description="torque of the string-tubes about active joint i on link i" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau_S_P[1]" valueReference="270" description="torque of the string-tubes about passive joint i on link i" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau_S_P[2]" valueReference="271" description="torque of the string-tubes about passive joint i on link i" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="tau_S_P[3]" valueReference="272" description="torque of the string-tubes about passive joint i on link i" causality="output" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="P_in" valueReference="273" description="power put in by tau_A and F_tip" causality="output" variability="continuous">
      <Real unit="W" />
    </ScalarVariable>
    <ScalarVariable name="P_diss" valueReference="274" description="power dissipated in all R elements (couplings and strings)" causality="output" variability="continuous">
      <Real unit="W" />
    </ScalarVariable>
    <ScalarVariable name="E_kin" valueReference="275" description="kinetic energy of the six links" causality="output" variability="continuous">
      <Real unit="J" />
    </ScalarVariable>
    <ScalarVariable name="E_stored" valueReference="276" description="energy stored in all C elements (couplings, strings) plus the gravitational potential -sum m g.r_C" causality="output" variability="continuous">
      <Real unit="J" />
    </ScalarVariable>
    <ScalarVariable name="W_in" valueReference="277" description="work put in since the start, integral of P_in" causality="output" variability="continuous">
      <Real unit="J" />
    </ScalarVariable>
    <ScalarVariable name="E_diss" valueReference="278" description="energy dissipated since the start, integral of P_diss" causality="output" variability="continuous">
      <Real unit="J" />
    </ScalarVariable>
    <ScalarVariable name="n_steps" valueReference="279" description="integrator: internal steps accepted since the start (what a setting costs)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="n_rejected" valueReference="280" description="integrator: internal steps rejected by its error control since the start" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="n_newton" valueReference="281" description="integrator: Newton iterations since the start (one right-hand side evaluation and one linear solve each)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable name="n_jacobians" valueReference="282" description="integrator: Jacobian evaluations since the start (114 complex-step right-hand sides each)" causality="output" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="130" />
      <Unknown index="131" />
      <Unknown index="132" />
      <Unknown index="133" />
      <Unknown index="134" />
      <Unknown index="135" />
      <Unknown index="136" />
      <Unknown index="137" />
      <Unknown index="138" />
      <Unknown index="139" />
      <Unknown index="140" />
      <Unknown index="141" />
      <Unknown index="142" />
      <Unknown index="143" />
      <Unknown index="144" />
      <Unknown index="145" />
      <Unknown index="146" />
      <Unknown index="147" />
      <Unknown index="148" />
      <Unknown index="149" />
      <Unknown index="150" />
      <Unknown index="151" />
      <Unknown index="152" />
      <Unknown index="153" />
      <Unknown index="154" />
      <Unknown index="155" />
      <Unknown index="156" />
      <Unknown index="157" />
      <Unknown index="158" />
      <Unknown index="159" />
      <Unknown index="160" />
      <Unknown index="161" />
      <Unknown index="162" />
      <Unknown index="163" />
      <Unknown index="164" />
      <Unknown index="165" />
      <Unknown index="166" />
      <Unknown index="167" />
      <Unknown index="168" />
      <Unknown index="169" />
      <Unknown index="170" />
      <Unknown index="171" />
      <Unknown index="172" />
      <Unknown index="173" />
      <Unknown index="174" />
      <Unknown index="175" />
      <Unknown index="176" />
      <Unknown index="177" />
      <Unknown index="178" />
      <Unknown index="179" />
      <Unknown index="180" />
      <Unknown index="181" />
      <Unknown index="182" />
      <Unknown index="183" />
      <Unknown index="184" />
      <Unknown index="185" />
      <Unknown index="186" />
      <Unknown index="187" />
      <Unknown index="188" />
      <Unknown index="189" />
      <Unknown index="190" />
      <Unknown index="191" />
      <Unknown index="192" />
      <Unknown index="193" />
      <Unknown index="194" />
      <Unknown index="195" />
      <Unknown index="196" />
      <Unknown index="197" />
      <Unknown index="198" />
      <Unknown index="199" />
      <Unknown index="200" />
      <Unknown index="201" />
      <Unknown index="202" />
      <Unknown index="203" />
      <Unknown index="204" />
      <Unknown index="205" />
      <Unknown index="206" />
      <Unknown index="207" />
      <Unknown index="208" />
      <Unknown index="209" />
      <Unknown index="210" />
      <Unknown index="211" />
      <Unknown index="212" />
      <Unknown index="213" />
      <Unknown index="214" />
      <Unknown index="215" />
      <Unknown index="216" />
      <Unknown index="217" />
      <Unknown index="218" />
      <Unknown index="219" />
      <Unknown index="220" />
      <Unknown index="221" />
      <Unknown index="222" />
      <Unknown index="223" />
      <Unknown index="224" />
      <Unknown index="225" />
      <Unknown index="226" />
      <Unknown index="227" />
      <Unknown index="228" />
      <Unknown index="229" />
      <Unknown index="230" />
      <Unknown index="231" />
      <Unknown index="232" />
      <Unknown index="233" />
      <Unknown index="234" />
      <Unknown index="235" />
      <Unknown index="236" />
      <Unknown index="237" />
      <Unknown index="238" />
      <Unknown index="239" />
      <Unknown index="240" />
      <Unknown index="241" />
      <Unknown index="242" />
      <Unknown index="243" />
      <Unknown index="244" />
      <Unknown index="245" />
      <Unknown index="246" />
      <Unknown index="247" />
      <Unknown index="248" />
      <Unknown index="249" />
      <Unknown index="250" />
      <Unknown index="251" />
      <Unknown index="252" />
      <Unknown index="253" />
      <Unknown index="254" />
      <Unknown index="255" />
      <Unknown index="256" />
      <Unknown index="257" />
      <Unknown index="258" />
      <Unknown index="259" />
      <Unknown index="260" />
      <Unknown index="261" />
      <Unknown index="262" />
      <Unknown index="263" />
      <Unknown index="264" />
      <Unknown index="265" />
      <Unknown index="266" />
      <Unknown index="267" />
      <Unknown index="268" />
      <Unknown index="269" />
      <Unknown index="270" />
      <Unknown index="271" />
      <Unknown index="272" />
      <Unknown index="273" />
      <Unknown index="274" />
      <Unknown index="275" />
      <Unknown index="276" />
      <Unknown index="277" />
      <Unknown index="278" />
      <Unknown index="279" />
      <Unknown index="280" />
      <Unknown index="281" />
      <Unknown index="282" />
      <Unknown index="283" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="106" />
      <Unknown index="107" />
      <Unknown index="108" />
      <Unknown index="109" />
      <Unknown index="110" />
      <Unknown index="111" />
      <Unknown index="112" />
      <Unknown index="113" />
      <Unknown index="114" />
      <Unknown index="115" />
      <Unknown index="116" />
      <Unknown index="117" />
      <Unknown index="118" />
      <Unknown index="119" />
      <Unknown index="120" />
      <Unknown index="121" />
      <Unknown index="122" />
      <Unknown index="123" />
      <Unknown index="130" />
      <Unknown index="131" />
      <Unknown index="132" />
      <Unknown index="133" />
      <Unknown index="134" />
      <Unknown index="135" />
      <Unknown index="136" />
      <Unknown index="137" />
      <Unknown index="138" />
      <Unknown index="139" />
      <Unknown index="140" />
      <Unknown index="141" />
      <Unknown index="142" />
      <Unknown index="143" />
      <Unknown index="144" />
      <Unknown index="145" />
      <Unknown index="146" />
      <Unknown index="147" />
      <Unknown index="148" />
      <Unknown index="149" />
      <Unknown index="150" />
      <Unknown index="151" />
      <Unknown index="152" />
      <Unknown index="153" />
      <Unknown index="154" />
      <Unknown index="155" />
      <Unknown index="156" />
      <Unknown index="157" />
      <Unknown index="158" />
      <Unknown index="159" />
      <Unknown index="160" />
      <Unknown index="161" />
      <Unknown index="162" />
      <Unknown index="163" />
      <Unknown index="164" />
      <Unknown index="165" />
      <Unknown index="166" />
      <Unknown index="167" />
      <Unknown index="168" />
      <Unknown index="169" />
      <Unknown index="170" />
      <Unknown index="171" />
      <Unknown index="172" />
      <Unknown index="173" />
      <Unknown index="174" />
      <Unknown index="175" />
      <Unknown index="176" />
      <Unknown index="177" />
      <Unknown index="178" />
      <Unknown index="179" />
      <Unknown index="180" />
      <Unknown index="181" />
      <Unknown index="182" />
      <Unknown index="183" />
      <Unknown index="184" />
      <Unknown index="185" />
      <Unknown index="186" />
      <Unknown index="187" />
      <Unknown index="188" />
      <Unknown index="189" />
      <Unknown index="190" />
      <Unknown index="191" />
      <Unknown index="192" />
      <Unknown index="193" />
      <Unknown index="194" />
      <Unknown index="195" />
      <Unknown index="196" />
      <Unknown index="197" />
      <Unknown index="198" />
      <Unknown index="199" />
      <Unknown index="200" />
      <Unknown index="201" />
      <Unknown index="202" />
      <Unknown index="203" />
      <Unknown index="204" />
      <Unknown index="205" />
      <Unknown index="206" />
      <Unknown index="207" />
      <Unknown index="208" />
      <Unknown index="209" />
      <Unknown index="210" />
      <Unknown index="211" />
      <Unknown index="212" />
      <Unknown index="213" />
      <Unknown index="214" />
      <Unknown index="215" />
      <Unknown index="216" />
      <Unknown index="217" />
      <Unknown index="218" />
      <Unknown index="219" />
      <Unknown index="220" />
      <Unknown index="221" />
      <Unknown index="222" />
      <Unknown index="223" />
      <Unknown index="224" />
      <Unknown index="225" />
      <Unknown index="226" />
      <Unknown index="227" />
      <Unknown index="228" />
      <Unknown index="229" />
      <Unknown index="230" />
      <Unknown index="231" />
      <Unknown index="232" />
      <Unknown index="233" />
      <Unknown index="234" />
      <Unknown index="235" />
      <Unknown index="236" />
      <Unknown index="237" />
      <Unknown index="238" />
      <Unknown index="239" />
      <Unknown index="240" />
      <Unknown index="241" />
      <Unknown index="242" />
      <Unknown index="243" />
      <Unknown index="244" />
      <Unknown index="245" />
      <Unknown index="246" />
      <Unknown index="247" />
      <Unknown index="248" />
      <Unknown index="249" />
      <Unknown index="250" />
      <Unknown index="251" />
      <Unknown index="252" />
      <Unknown index="253" />
      <Unknown index="254" />
      <Unknown index="255" />
      <Unknown index="256" />
      <Unknown index="257" />
      <Unknown index="258" />
      <Unknown index="259" />
      <Unknown index="260" />
      <Unknown index="261" />
      <Unknown index="262" />
      <Unknown index="263" />
      <Unknown index="264" />
      <Unknown index="265" />
      <Unknown index="266" />
      <Unknown index="267" />
      <Unknown index="268" />
      <Unknown index="269" />
      <Unknown index="270" />
      <Unknown index="271" />
      <Unknown index="272" />
      <Unknown index="273" />
      <Unknown index="274" />
      <Unknown index="275" />
      <Unknown index="276" />
      <Unknown index="277" />
      <Unknown index="278" />
      <Unknown index="279" />
      <Unknown index="280" />
      <Unknown index="281" />
      <Unknown index="282" />
      <Unknown index="283" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
