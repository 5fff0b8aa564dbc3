<routes>
    <vehicle depart="0" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_7_0"><route edges="131 117 209"></route></vehicle>
    <vehicle depart="0" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_0"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="0" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_0"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="0" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_0"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="0" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_0"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="0" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_0"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="0" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_0"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="2" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_1"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="2" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_1"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="2" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_2"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="3" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_2"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="3" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_1"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="4" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_2"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="4" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_3"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="4" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_1"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="5" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_2"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="5" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_3"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="6" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_4"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="7" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_3"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="7" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_3"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="7" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_5"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="8" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_5"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="8" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_6"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="9" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_4"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="9" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_7"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="10" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_4"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="10" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_6"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="10" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_3"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="11" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_5"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="11" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_8"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="12" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_7"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="12" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_9"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="13" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_8"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="14" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_6"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="14" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_10"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="14" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_4"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="15" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_6"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="15" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_9"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="16" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_7"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="17" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_10"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="17" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_12"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="17" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_104_5"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="18" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_7"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="18" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_11"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="18" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_8"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="18" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_13"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="18" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_4"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="20" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_8"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="20" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_12"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="21" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_1"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="21" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_9"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="21" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_15"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="21" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_6"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="23" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_9"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="23" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_10"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="24" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_14"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="24" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_17"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="24" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_7"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="25" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_15"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="25" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_11"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="25" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_18"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="27" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_16"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="27" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_19"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="27" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_6"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="28" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_11"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="28" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_12"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="28" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_20"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="28" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_8"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="29" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_17"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="29" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_21"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="30" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_18"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="30" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_13"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="31" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_22"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="32" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_19"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="32" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_3_7"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="33" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_13"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="33" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_14"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="34" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_20"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="34" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_24"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="34" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_1"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="35" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_15"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="35" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_25"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="35" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_10"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="36" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_14"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="36" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_21"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="37" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_22"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="37" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_16"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="37" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_80_26"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="38" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_27"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="39" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_15"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="39" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_23"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="39" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_28"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="39" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_11"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="40" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_17"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="41" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_700_16"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 120 117 209"></route></vehicle>
    <vehicle depart="41" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_24"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="42" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_10_2"><route edges="131 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="42" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_25"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="42" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_18"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="42" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_30"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="42" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_2_12"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="44" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_17"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="44" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_19"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="44" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_31"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="45" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_32"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="45" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_10"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="46" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_27"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="46" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_33"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="46" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_13"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="47" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_18"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="47" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_20"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="48" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_28"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="49" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_19"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="49" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_29"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="49" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_21"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="49" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_35"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="49" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_9_14"><route edges="13 104 16 37 36 40 153 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="50" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_11"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="51" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_30"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="51" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_22"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="51" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_36"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="52" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_20"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="52" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_37"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="53" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_31"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="53" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_15"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="54" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_21"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="54" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_32"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="54" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_23"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="54" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_38"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="55" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_39"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="55" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_12"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="56" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_33"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="56" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_24"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="56" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_40"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="56" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_16"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="57" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_22"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="58" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_34"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="58" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_25"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="58" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_41"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="59" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_42"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="59" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_13"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="60" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_23"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="60" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_35"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="60" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_17"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="61" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_36"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="61" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_26"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="62" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_24"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="63" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_37"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="63" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_27"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="64" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_3"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="64" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_45"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="64" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_14"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="64" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_18"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="65" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_25"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="65" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_38"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="65" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_46"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="66" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_39"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="66" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_28"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="66" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_47"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="67" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_26"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="67" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_19"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="68" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_40"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="68" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_29"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="68" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_48"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="69" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Turati_3_2"><route edges="195 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="70" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_27"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="70" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_41"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="70" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_30"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="71" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_50"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="71" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_20"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="72" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_42"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="73" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_28"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="73" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_43"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="73" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_31"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="73" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_32_16"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="74" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_52"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="74" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_21"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="75" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_29"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="75" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_44"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="75" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_32"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="75" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_53"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="76" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_54"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="77" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_45"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="77" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_33"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="77" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_17"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="78" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_700_30"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 120 117 209"></route></vehicle>
    <vehicle depart="79" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_56"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="80" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_31"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="80" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_34"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="81" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_57"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="81" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_23"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="82" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_48"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="82" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_35"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="82" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_58"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="82" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_18"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="83" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_32"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="84" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_49"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="84" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_36"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="84" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_59"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="85" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_50"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="85" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_60"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="85" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_24"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="86" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_33"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="86" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_61"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="87" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_51"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="87" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_37"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="87" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_19"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="88" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_34"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="88" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_62"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="88" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_25"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="89" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_52"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="89" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_38"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="89" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_63"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="90" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_53"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="91" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_700_35"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 120 117 209"></route></vehicle>
    <vehicle depart="91" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_64"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="92" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_54"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="92" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_39"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="92" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_65"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="92" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_26"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="93" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_66"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="94" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_36"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="94" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_55"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="94" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_40"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="95" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_67"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="96" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_37"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="96" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_56"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="96" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_41"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="96" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_68"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="96" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_27"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="97" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_57"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="99" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_38"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="99" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_58"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="99" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_42"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="99" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_70"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="99" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_28"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="101" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_39"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="101" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_59"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="101" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_43"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="101" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_71"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="102" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_60"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="102" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_72"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="103" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_44"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="103" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_73"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="103" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_29"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="104" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_40"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="104" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_61"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="104" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Turati_3_3"><route edges="195 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="105" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_23"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="106" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_62"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="106" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_45"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="106" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_30"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="107" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_5"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="107" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_41"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="108" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_63"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="108" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_46"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="108" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_76"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="109" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_42"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="109" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_64"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="109" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_77"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="110" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_47"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="110" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_31"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="111" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_65"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="111" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_78"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="112" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_43"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="112" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_79"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="113" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_66"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="113" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_48"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="113" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_80"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="113" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_32"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="114" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_44"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="114" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_67"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="114" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_25"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="115" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_49"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="115" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_81"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="116" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_68"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="116" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_82"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="117" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_45"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="117" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_50"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="118" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_69"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="118" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_83"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="119" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_84"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="120" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_46"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="120" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_70"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="120" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_1_51"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="121" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_71"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="121" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_85"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="122" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_11_47"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="122" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_52"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="122" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_86"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="123" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_72"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="123" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_87"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="123" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_27"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="124" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_35"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="125" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_48"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="125" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_73"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="125" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_53"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="125" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_88"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="126" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_89"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="127" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_54"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="128" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_6"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="128" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_49"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="128" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_75"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="128" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_90"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="128" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_28"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="128" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_8_36"><route edges="13 104 16 37 36 40 153 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 134 134b"></route></vehicle>
    <vehicle depart="129" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_55"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="129" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_91"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="130" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_50"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="130" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_76"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="131" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_92"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="131" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_37"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="132" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_77"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="132" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_56"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="132" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_93"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="133" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_11_51"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="133" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_78"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="133" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_94"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="134" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_57"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="135" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_52"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="135" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_79"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="135" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_95"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="135" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_8_38"><route edges="13 104 16 37 36 40 153 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 134 134b"></route></vehicle>
    <vehicle depart="136" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_58"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="136" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_96"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="137" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_80"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="137" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_30"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="138" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_53"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="138" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_81"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="138" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_97"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="138" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_9_39"><route edges="13 104 16 37 36 40 153 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="139" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_59"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="139" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_98"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="140" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_99"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="141" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_54"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="141" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_1_60"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="142" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_83"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="142" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_100"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="142" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_31"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="142" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_40"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="143" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_55"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="143" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_61"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="143" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_101"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="144" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_84"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="145" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_85"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="145" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_2_41"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="146" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_56"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="146" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_62"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="146" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_103"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="146" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_32"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="147" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_86"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="148" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_90_57"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="148" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_63"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="148" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_104"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="149" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_1_87"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="149" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_105"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="150" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_7"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="150" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_88"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="150" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_64"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="150" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_106"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="151" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_58"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="152" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_107"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="152" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_43"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="153" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_65"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="153" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_108"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="154" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_90"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="155" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_66"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="155" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_109"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="155" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_34"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="156" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_60"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="156" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_91"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="156" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_110"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="156" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_44"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="157" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_92"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="158" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_67"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="158" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_111"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="159" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_61"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="159" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_93"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="159" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_112"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="160" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_68"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="160" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_113"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="160" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_35"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="160" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_45"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="161" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_62"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="161" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_94"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="162" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_95"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="162" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_69"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="162" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_114"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="163" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_115"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="163" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_46"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="164" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_63"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="164" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_96"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="165" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_70"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="165" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_73_36"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="166" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_97"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="166" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_117"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="167" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_64"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="167" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_71"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="167" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_47"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="168" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_98"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="168" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_118"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="169" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_65"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="169" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_99"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="169" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_72"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="169" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_119"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="169" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_37"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="170" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_120"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="171" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_8"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="171" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_100"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="172" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_66"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="172" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_73"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="173" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_101"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="173" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_122"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="174" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_74"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="174" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_5"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="174" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_38"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="174" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_92_49"><route edges="13 104 16 37 36 40 41 160 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="175" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_67"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="175" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_123"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="176" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_103"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="176" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_75"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="176" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_124"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="177" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_68"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="177" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_50"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="178" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_104"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="178" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_125"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="178" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_39"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="179" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_76"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="179" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_126"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="180" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_69"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="180" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_105"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="180" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_127"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="181" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_106"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="181" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_77"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="181" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_51"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="182" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_70"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="182" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_128"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="183" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_107"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="183" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_129"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="183" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_40"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="184" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_78"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="184" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_52"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="185" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_71"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="185" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_1_108"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="186" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_109"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="186" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_79"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="186" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_131"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="187" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_132"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="188" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_72"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="188" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_110"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="188" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_80"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="188" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_41"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="189" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_133"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="190" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_73"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="190" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_111"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="190" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_134"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="191" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_81"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="192" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_112"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="192" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_135"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="192" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_42"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="193" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_74"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="193" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_113"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="193" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_82"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="193" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_136"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="195" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_75"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="195" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_114"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="195" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_83"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="195" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_137"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="195" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_55"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="196" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_138"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="197" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_115"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="197" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_43"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="198" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_76"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="198" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_116"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="198" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_84"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="199" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_140"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="199" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_56"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="200" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_117"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="200" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_85"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="200" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_141"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="201" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_77"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="201" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_44"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="202" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_118"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="202" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_86"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="202" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_142"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="202" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_57"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="203" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_78"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="203" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_143"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="204" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_119"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="205" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_1_87"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="205" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_144"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="206" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_145"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="206" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_73_45"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="206" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_58"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="207" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_88"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="207" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_146"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="208" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_80"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="209" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_122"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="209" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_89"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="209" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_6"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="209" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_59"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="210" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_123"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="210" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_148"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="210" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_46"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="211" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_81"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="212" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_124"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="212" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_90"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="212" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_80_149"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="213" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_150"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="213" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_60"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="214" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_10"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="214" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_82"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="214" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_125"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="214" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_91"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="215" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_151"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="215" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_47"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="216" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_83"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="216" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_152"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="216" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_61"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="217" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_92"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="217" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_153"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="219" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_84"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="219" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_128"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="219" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_93"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="220" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_155"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="220" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_48"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="220" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_62"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="221" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_129"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="221" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_94"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="222" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_85"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="222" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_130"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="222" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_156"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="224" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_86"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="224" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_95"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="225" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_158"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="226" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_132"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="226" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_96"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="226" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_159"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="227" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_87"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="227" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_160"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="227" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_64"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="228" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_97"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="229" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_88"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="229" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_161"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="229" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_50"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="230" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_162"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="231" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_135"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="231" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_98"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="231" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_5_65"><route edges="8 9 211 45 44 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="232" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_89"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="232" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_163"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="233" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_136"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="233" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_99"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="233" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_164"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="234" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_66"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="235" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_11"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="235" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_90"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="235" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_100"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="236" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_138"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="236" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_166"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="237" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_91"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="237" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_167"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="238" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_139"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="238" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_101"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="238" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_52"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="238" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_67"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="239" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_168"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="240" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_92"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="240" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_102"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="240" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_169"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="241" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_141"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="241" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_68"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="242" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_93"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="242" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_103"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="242" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_170"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="243" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_142"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="243" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_171"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="243" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_53"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="244" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Turati_1_7"><route edges="195 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="245" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_94"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="245" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_143"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="245" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_104"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="246" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_144"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="247" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_105"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="247" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_174"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="248" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_95"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="248" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_145"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="249" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_175"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="249" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_92_70"><route edges="13 104 16 37 36 40 41 160 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="250" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_96"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="250" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_146"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="250" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_106"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="250" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_176"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="252" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_147"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="252" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_107"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="252" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_177"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="252" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_2_71"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="253" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_97"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="253" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_148"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="253" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_178"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="254" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_108"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="254" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_179"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="255" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_149"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="256" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_8_98"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 134 134b"></route></vehicle>
    <vehicle depart="256" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_180"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="256" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_56"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="256" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_72"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="257" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_12"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="257" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_150"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="257" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_109"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="257" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_181"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="258" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_99"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="258" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_151"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="259" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_110"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="259" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_182"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="259" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_73"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="260" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_152"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="260" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_183"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="261" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_100"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="261" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_111"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="261" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_57"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="262" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_153"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="262" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_184"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="263" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_101"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="263" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_185"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="263" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_74"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="264" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_112"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="264" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_186"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="265" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_155"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="266" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_102"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="266" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_113"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="266" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_187"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="267" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_156"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="267" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_188"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="268" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_114"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="269" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_103"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="269" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_157"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="269" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_189"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="270" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_158"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="270" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_190"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="270" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_59"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="270" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_102_76"><route edges="13 104 16 37 36 40 41 160 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="271" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_104"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="271" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_115"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="271" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_191"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="272" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_159"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="273" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_116"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="273" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_192"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="273" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_77"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="274" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_105"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="274" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_160"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="274" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_193"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="276" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_106"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="276" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_161"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="276" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_117"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="276" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_194"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="277" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_162"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="277" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_195"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="277" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_78"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="278" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_7_13"><route edges="131 117 209"></route></vehicle>
    <vehicle depart="278" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_118"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="279" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_107"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="279" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_163"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="279" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_196"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="279" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Turati_1_8"><route edges="195 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="280" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_119"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="280" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_197"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="281" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_198"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="281" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_2_79"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="282" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_108"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="282" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_165"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="283" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_120"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="284" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_109"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="284" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_166"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="284" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_200"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="284" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_82_62"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="284" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_80"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="285" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_121"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="286" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_167"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="286" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_201"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="287" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_110"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="287" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_122"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="288" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_81"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="289" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_111"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="289" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_169"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="290" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_123"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="291" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_170"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="291" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_205"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="291" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_82"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="292" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_112"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="292" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_124"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="293" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_171"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="293" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_206"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="293" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_64"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="294" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_172"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="294" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_125"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="294" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_207"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="295" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_113"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="295" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_83"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="296" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_173"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="296" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_208"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="297" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_114"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="297" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_126"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="297" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_209"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="298" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_174"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="298" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_65"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="298" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_84"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="299" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_127"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="299" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_210"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="300" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_9_14"><route edges="131 119 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="300" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_8_115"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 134 134b"></route></vehicle>
    <vehicle depart="300" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_175"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="300" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_211"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="301" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_176"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="301" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_1_128"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="301" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_212"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="302" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_73_66"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="302" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_85"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="303" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_116"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="303" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_177"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="303" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_213"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="304" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_129"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="304" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_214"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="305" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_117"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="305" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_178"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="305" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_86"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="306" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_179"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="306" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_130"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="307" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_216"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="307" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_67"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="308" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_118"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="309" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_131"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="310" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_119"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="310" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_181"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="310" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_218"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="311" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_132"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="311" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_219"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="312" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_182"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="313" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_120"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="313" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_183"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="313" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_133"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="313" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_220"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="313" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_88"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="314" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_221"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="314" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Turati_1_9"><route edges="195 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="315" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_184"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="316" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_121"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="316" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_134"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="316" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_222"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="316" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_69"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="316" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_5_89"><route edges="8 9 211 45 44 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="318" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_122"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="318" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_186"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="318" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_135"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="318" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_224"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="320" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_187"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="320" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_136"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="320" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_225"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="320" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_92_90"><route edges="13 104 16 37 36 40 41 160 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="321" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_11_15"><route edges="131 119 116 46 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="321" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_123"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="321" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_226"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="322" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_188"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="323" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_124"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="323" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_137"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="323" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_227"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="323" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_102_91"><route edges="13 104 16 37 36 40 41 160 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="324" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_189"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="324" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_228"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="325" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_138"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="326" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_125"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="326" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_229"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="327" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_191"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="327" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_139"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="327" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_230"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="327" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_92"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="328" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_231"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="329" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_700_126"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 120 117 209"></route></vehicle>
    <vehicle depart="329" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_192"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="330" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_193"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="330" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_1_140"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="330" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_232"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="330" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_93"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="331" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_127"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="331" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_233"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="332" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_194"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="332" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_141"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="333" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_234"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="334" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_8_128"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 134 134b"></route></vehicle>
    <vehicle depart="334" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_195"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="334" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_142"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="334" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_73"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="334" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_94"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="336" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_196"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="336" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_236"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="337" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_129"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="337" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_2_197"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="337" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_143"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="337" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_237"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="339" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_130"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="339" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_198"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="339" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_144"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="339" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_74"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="340" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_239"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="341" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_199"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="341" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_240"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="342" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_16"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="342" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_131"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="342" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_200"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="342" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_145"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="343" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_241"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="343" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_82_75"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="344" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_132"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="344" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_201"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="344" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_146"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="344" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_242"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="345" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_9_97"><route edges="13 104 16 37 36 40 153 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="346" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_202"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="346" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_147"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="346" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_243"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="347" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_133"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="347" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_244"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="348" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_203"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="348" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_76"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="348" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_98"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="349" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_204"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="349" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_148"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="349" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_10"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="350" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_134"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="350" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_246"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="351" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_149"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="351" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_247"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="352" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_135"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="352" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_99"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="353" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_206"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="353" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_150"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="353" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_248"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="353" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_77"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="354" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_207"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="354" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_249"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="355" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_136"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="356" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_208"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="356" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_151"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="356" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_250"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="357" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_78"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="358" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_209"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="358" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_152"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="358" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_252"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="359" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_9_101"><route edges="13 104 16 37 36 40 153 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="360" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_138"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="360" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_210"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="360" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_153"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="360" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_253"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="361" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_211"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="361" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_254"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="362" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_92_102"><route edges="13 104 16 37 36 40 41 160 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="363" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_139"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="363" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_212"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="363" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_154"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="363" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_255"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="364" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_17"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="364" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_256"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="365" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_140"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="365" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_213"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="365" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_155"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="366" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_214"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="366" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_32_80"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="366" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_103"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="367" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_258"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="368" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_141"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="368" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_215"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="368" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_156"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="368" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_259"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="369" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_104"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="370" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_142"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="370" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_157"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="370" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_260"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="371" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_261"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="372" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_158"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="373" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_143"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="373" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_2_105"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="374" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_263"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="375" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_219"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="375" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_159"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="375" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_264"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="376" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_144"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="376" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_82"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="377" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_220"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="377" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_160"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="377" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_265"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="377" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_2_106"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="378" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_145"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="378" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_221"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="378" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_266"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="379" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_161"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="380" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_222"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="380" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_267"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="380" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_83"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="380" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_107"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="381" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_146"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="381" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_268"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="382" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_223"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="382" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_162"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="383" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_80_269"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="384" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_147"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="384" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_224"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="384" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_163"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="384" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_270"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="384" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_11"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="384" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_9_108"><route edges="13 104 16 37 36 40 153 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="385" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_18"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="385" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_225"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="385" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_271"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="385" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_32_84"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="386" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_148"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="386" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_164"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="387" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_226"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="387" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_272"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="388" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_273"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="389" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_149"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="389" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_227"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="389" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_165"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="390" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_228"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="390" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_274"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="391" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_150"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="391" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_166"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="391" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_275"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="392" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_229"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="393" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_167"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="393" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_276"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="394" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_151"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="394" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_230"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="394" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_277"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="394" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_86"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="394" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_111"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="395" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_278"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="396" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_231"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="396" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_168"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="397" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_152"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="397" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_232"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="397" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_279"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="398" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_169"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="398" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_280"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="398" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_73_87"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="398" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_112"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="399" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_153"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="399" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_233"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="401" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_234"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="401" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_170"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="401" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_282"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="401" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_113"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="402" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_154"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="402" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_235"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="403" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_171"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="403" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_283"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="403" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_88"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="404" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_155"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="404" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_236"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="404" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_284"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="405" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_172"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="405" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_285"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="405" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_114"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="406" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_237"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="407" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_8_156"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 134 134b"></route></vehicle>
    <vehicle depart="407" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_286"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="408" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_238"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="408" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_173"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="408" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_287"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="408" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_89"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="409" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_239"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="409" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_115"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="410" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_157"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="410" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_174"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="410" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_288"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="411" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_240"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="411" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_289"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="412" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_158"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="412" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_175"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="412" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_290"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="412" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_116"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="413" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_241"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="414" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_242"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="414" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_291"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="415" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_159"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="415" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_176"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="415" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_292"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="416" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_243"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="416" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_117"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="417" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_160"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="417" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_177"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="417" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_32_91"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="418" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_244"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="418" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_294"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="419" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_1_178"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="419" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Turati_1_12"><route edges="195 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="420" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_161"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="420" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_2_245"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="420" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_295"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="421" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_246"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="421" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_92"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="422" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_179"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="422" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_297"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="423" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_162"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="423" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_247"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="423" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_119"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="424" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_180"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="424" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_298"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="425" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_163"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="425" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_248"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="425" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_299"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="426" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_249"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="426" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_181"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="426" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_120"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="427" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_300"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="428" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_10_20"><route edges="131 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="428" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_164"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="428" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_301"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="429" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_182"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="430" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_251"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="430" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_93_121"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="431" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_165"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="431" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_183"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="431" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_303"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="432" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_252"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="432" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_80_304"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="433" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_91_166"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="433" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_253"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="434" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_184"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="434" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_305"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="435" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_254"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="435" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_306"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="435" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_95"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="436" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_8_167"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 134 134b"></route></vehicle>
    <vehicle depart="436" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_185"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="437" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_255"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="437" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_307"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="437" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_5_123"><route edges="8 9 211 45 44 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="438" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_168"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="438" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_256"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="438" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_186"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="440" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_257"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="440" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_309"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="440" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_96"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="441" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_169"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="441" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_187"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="441" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_310"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="441" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_124"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="442" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_258"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="442" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_80_311"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="443" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_188"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="444" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_170"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="444" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_259"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="444" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_312"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="444" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_82_97"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="444" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_125"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="445" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_260"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="445" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_189"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="445" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_313"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="446" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_171"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="447" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_261"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="447" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_314"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="448" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_190"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="448" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_315"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="448" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_126"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="449" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_21"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="449" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_172"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="449" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_262"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="449" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_98"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="450" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_263"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="450" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_191"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="450" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_316"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="451" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_173"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="451" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_317"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="451" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_127"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="452" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_2_264"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="452" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_192"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="452" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_318"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="454" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_174"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="454" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_265"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="454" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_319"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="454" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_9_13"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="454" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_99"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="455" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_193"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="455" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_320"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="455" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_128"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="456" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_266"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="457" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_175"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="457" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_267"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="457" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_194"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="457" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_321"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="458" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_322"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="458" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_129"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="459" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_176"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="459" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_268"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="459" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_323"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="460" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_195"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="461" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_269"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="461" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_324"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="462" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_91_177"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="462" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_5_270"><route edges="210 43[0] 118 65 200 60"></route></vehicle>
    <vehicle depart="462" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_196"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="462" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_325"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="462" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_130"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="463" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_101"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="464" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_1_271"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="464" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_197"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="464" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_326"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="465" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_178"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="466" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_272"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="466" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_103_131"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="467" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_179"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="467" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_198"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="467" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_328"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="467" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_102"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="468" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_273"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="468" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_329"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="469" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_274"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="469" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_199"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="469" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_330"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="469" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_132"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="470" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_180"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="471" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_7_22"><route edges="131 117 209"></route></vehicle>
    <vehicle depart="471" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_275"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="471" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_200"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="471" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_331"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="472" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_181"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="472" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_332"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="473" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_276"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="473" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_133"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="474" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_277"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="474" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_201"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="474" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_333"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="476" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_278"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="476" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_202"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="476" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_134"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="477" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_335"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="478" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_183"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="478" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_279"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="478" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_203"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="478" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_336"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="479" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_337"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="480" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_184"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="480" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_280"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="481" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_281"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="481" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_204"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="481" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_338"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="481" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_105"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="482" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_339"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="483" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_185"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="483" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_282"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="483" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_205"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="483" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_136"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="484" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_340"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="485" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_186"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="485" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_283"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="485" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_206"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="485" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_341"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="486" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_284"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="486" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_106"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="487" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_342"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="487" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_137"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="488" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_187"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="488" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_285"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="488" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_207"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="488" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_343"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="489" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_344"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="489" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_14"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="490" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_286"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="490" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_208"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="490" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_107"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="490" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_138"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="491" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_188"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="491" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_345"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="492" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_23"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="492" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_287"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="492" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_346"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="493" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_189"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="493" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_288"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="493" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_209"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="494" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_347"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="494" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_139"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="495" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_289"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="495" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_210"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="496" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_190"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="496" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_349"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="497" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_290"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="497" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_211"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="498" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_191"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="498" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_350"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="498" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_140"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="499" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_351"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="500" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_292"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="500" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_212"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="501" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_192"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="501" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_352"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="501" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_141"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="502" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_293"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="502" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_213"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="502" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_353"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="504" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_193"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="504" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_294"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="504" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_214"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="504" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_110"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="505" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_295"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="505" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_355"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="505" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_142"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="506" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_194"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="506" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_356"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="507" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_2_296"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="507" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_215"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="508" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_357"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="508" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_143"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="509" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_195"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="509" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_297"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="509" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_216"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="509" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_358"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="509" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_111"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="510" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_298"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="511" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_217"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="511" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_359"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="512" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_196"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="512" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_299"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="512" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_360"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="512" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_144"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="513" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_112"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="514" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_1_24"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="514" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_197"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="514" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_300"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="514" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_218"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="514" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_361"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="515" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_362"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="515" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_145"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="516" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_301"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="516" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_219"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="516" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_363"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="517" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_198"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="518" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_113"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="519" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_199"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="519" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_303"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="519" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_220"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="519" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_146"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="521" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_304"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="521" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_221"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="521" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_366"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="522" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_200"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="522" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_367"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="522" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_147"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="523" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_222"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="524" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_306"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="524" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_368"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="524" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_15"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="525" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_201"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="525" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_369"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="526" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_307"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="526" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_223"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="526" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_370"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="526" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_148"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="527" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_202"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="527" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_115"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="528" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_308"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="528" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_224"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="528" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_371"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="529" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_309"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="529" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_372"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="530" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_203"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="530" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_225"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="530" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_149"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="531" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_310"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="531" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_116"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="532" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_204"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="532" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_374"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="533" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_311"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="533" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_226"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="533" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_9_150"><route edges="13 104 16 37 36 40 153 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="534" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_312"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="534" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_375"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="535" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_10_25"><route edges="131 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="535" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_205"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="535" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_227"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="535" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_376"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="536" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_313"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="536" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_377"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="536" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_117"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="537" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_228"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="537" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_151"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="538" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_206"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="538" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_314"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="538" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_378"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="539" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_379"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="540" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_207"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="540" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_315"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="540" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_229"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="540" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_152"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="541" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_316"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="541" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_380"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="541" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_73_118"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="542" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_230"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="543" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_208"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="543" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_317"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="543" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_382"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="544" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_231"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="545" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_318"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="545" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_383"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="545" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_119"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="546" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_209"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="546" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_319"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="546" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_384"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="547" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_232"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="547" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_93_154"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="548" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_210"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="548" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_320"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="548" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_80_385"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="549" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_233"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="549" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_386"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="550" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_321"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="550" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_120"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="551" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_211"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="551" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_387"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="551" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_155"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="552" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_322"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="552" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_234"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="552" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_388"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="553" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_212"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="553" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_323"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="553" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_389"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="554" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_235"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="554" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_156"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="555" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_324"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="555" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_390"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="556" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_213"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="556" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_236"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="557" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_7_26"><route edges="131 117 209"></route></vehicle>
    <vehicle depart="557" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_325"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="558" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_326"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="558" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_392"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="558" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_157"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="559" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_214"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="559" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_237"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="559" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_393"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="559" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_11_16"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="560" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_327"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="561" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_215"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="561" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_238"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="561" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_394"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="562" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_395"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="562" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_158"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="563" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_239"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="564" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_216"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="564" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_123"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="565" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_330"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="565" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_397"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="565" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_159"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="566" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_217"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="566" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_240"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="566" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_80_398"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="567" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_331"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="568" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_241"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="568" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_399"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="568" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_124"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="569" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_218"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="569" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_332"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="569" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_400"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="569" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_160"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="570" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_333"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="570" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_242"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="571" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_401"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="572" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_219"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="572" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_334"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="572" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_402"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="572" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_161"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="573" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_243"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="573" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_403"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="574" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_220"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="574" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_335"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="575" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_244"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="575" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_404"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="576" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_336"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="576" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_405"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="576" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_162"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="577" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_221"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="577" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_337"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="577" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_245"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="578" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_27"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="578" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_406"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="579" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_222"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="579" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_338"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="579" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_407"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="580" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_246"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="581" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_339"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="581" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_408"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="582" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_223"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="582" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_340"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="582" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_247"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="582" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_409"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="583" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_410"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="583" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_164"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="584" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_341"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="585" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_224"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="585" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_248"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="585" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_411"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="586" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_342"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="586" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_412"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="586" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_165"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="587" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_225"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="587" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_249"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="587" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_73_128"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="588" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_343"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="588" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_413"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="589" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_344"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="589" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_250"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="589" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_414"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="590" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_226"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="590" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_80_415"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="590" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_166"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="591" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_345"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="591" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_73_129"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="592" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_251"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="592" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_416"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="593" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_227"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="594" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_347"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="594" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_252"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="594" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_9_17"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="595" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_228"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="595" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_418"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="596" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_348"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="596" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_253"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="596" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_419"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="597" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_168"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="598" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_229"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="598" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_349"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="598" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_420"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="599" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_254"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="599" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_80_421"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="600" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_28"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="600" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_230"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="601" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_351"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="601" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_255"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="601" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_169"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="602" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_423"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="603" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_231"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="603" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_352"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="603" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_256"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="605" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_353"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="605" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_132"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="606" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_232"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="606" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_354"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="606" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_257"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="606" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_426"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="608" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_233"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="608" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_355"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="608" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_258"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="608" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_427"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="608" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_171"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="610" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_356"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="611" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_700_234"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 120 117 209"></route></vehicle>
    <vehicle depart="611" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_259"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="611" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_93_172"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="612" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_1_357"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="612" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_430"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="613" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_235"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="613" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_358"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="613" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_260"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="613" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_431"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="614" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_134"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="615" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_359"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="615" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_261"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="615" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_432"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="615" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_173"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="616" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_236"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="616" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_433"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="617" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_360"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="618" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_361"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="618" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_262"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="618" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_434"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="618" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_174"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="619" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_237"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="619" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_435"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="620" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_362"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="620" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_263"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="620" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_436"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="621" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_29"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="621" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_238"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="622" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_5_363"><route edges="210 43[0] 118 65 200 60"></route></vehicle>
    <vehicle depart="622" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_264"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="622" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_437"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="622" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_102_175"><route edges="13 104 16 37 36 40 41 160 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="623" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_438"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="624" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_239"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="624" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_364"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="625" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_365"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="625" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_265"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="625" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_439"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="626" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_240"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="626" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_176"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="627" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_366"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="627" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_266"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="628" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_441"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="629" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_241"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="629" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_367"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="629" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_267"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="629" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_442"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="629" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Turati_3_18"><route edges="195 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="629" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_177"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="630" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_368"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="632" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_91_242"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="632" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_268"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="632" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_444"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="633" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_445"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="633" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_178"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="634" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_243"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="634" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_370"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="634" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_269"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="635" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_446"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="636" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_270"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="636" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_447"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="636" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_179"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="637" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_244"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="637" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_372"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="637" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_448"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="637" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_73_139"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="639" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_373"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="639" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_271"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="639" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_449"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="640" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_245"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="640" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_102_180"><route edges="13 104 16 37 36 40 41 160 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="641" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_374"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="641" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_272"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="642" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_30"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="642" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_246"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="642" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_375"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="642" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_451"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="643" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_452"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="643" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_2_181"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="644" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_376"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="644" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_273"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="645" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_247"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="645" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_453"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="646" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_377"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="646" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_274"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="646" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_454"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="646" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_141"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="647" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_248"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="647" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_182"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="648" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_378"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="648" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_275"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="649" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_379"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="650" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_249"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="650" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_457"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="650" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_183"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="651" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_380"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="651" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_276"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="651" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_142"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="652" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_458"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="653" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_250"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="653" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_381"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="653" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_277"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="653" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_459"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="654" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_382"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="654" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_184"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="655" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_251"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="655" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_278"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="655" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_460"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="656" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_383"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="656" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_461"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="657" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_462"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="658" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_252"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="658" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_384"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="658" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_279"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="658" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_185"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="659" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_463"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="660" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_253"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="660" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_385"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="660" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_280"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="660" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_144"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="661" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_386"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="662" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_281"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="663" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_254"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="663" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_387"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="663" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_466"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="664" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_19"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="665" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_388"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="665" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_282"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="665" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_467"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="665" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_187"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="666" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_255"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="666" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_389"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="666" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_468"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="667" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_283"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="667" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_469"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="668" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_256"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="668" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_390"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="668" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_2_188"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="669" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_284"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="669" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_470"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="669" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_146"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="670" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_391"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="671" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_257"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="672" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_285"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="672" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_472"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="672" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_93_189"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="673" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_393"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="673" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_473"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="674" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_258"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="674" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_286"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="674" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_147"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="675" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_394"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="675" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_474"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="676" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_259"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="676" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_475"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="677" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_395"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="677" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_287"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="677" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_476"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="678" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_396"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="678" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_148"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="679" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_260"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="679" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_288"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="679" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_477"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="679" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_191"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="680" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_397"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="680" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_478"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="681" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_261"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="681" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_289"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="682" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_398"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="682" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_479"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="683" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_480"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="683" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_149"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="683" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_192"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="684" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_262"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="684" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_2_399"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="684" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_290"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="684" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_481"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="685" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_32"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="685" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_400"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="686" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_291"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="686" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_482"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="686" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_193"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="687" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_263"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="687" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_401"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="687" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_483"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="688" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_292"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="689" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_264"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="689" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_402"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="689" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_484"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="690" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_403"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="690" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_485"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="690" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_194"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="691" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_293"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="692" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_265"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="692" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_404"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="692" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_486"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="692" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_151"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="693" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_294"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="693" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_487"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="694" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_266"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="694" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_405"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="694" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_488"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="695" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_295"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="696" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_406"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="696" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_489"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="697" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_407"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="697" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_196"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="698" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_296"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="699" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_408"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="699" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_20"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="700" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_268"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="700" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_297"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="700" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_492"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="700" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_102_197"><route edges="13 104 16 37 36 40 41 160 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="701" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_409"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="702" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_269"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="702" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_410"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="702" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_493"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="703" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_298"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="703" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_494"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="704" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_411"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="704" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_198"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="705" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_270"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="705" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_299"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="706" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_412"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="707" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_33"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="707" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_271"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="707" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_300"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="707" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_497"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="708" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_413"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="709" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_414"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="709" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_498"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="710" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_272"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="710" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_301"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="710" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_499"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="710" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_155"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="711" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_415"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="711" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_200"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="712" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_302"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="712" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_500"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="713" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_91_273"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="713" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_416"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="713" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_501"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="714" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_417"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="714" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_303"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="714" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_502"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="715" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_274"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="715" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_201"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="716" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_418"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="716" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_503"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="717" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_304"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="717" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_504"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="718" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_275"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="718" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_419"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="718" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_202"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="719" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_305"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="719" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_505"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="720" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_420"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="720" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_506"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="721" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_276"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="721" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_421"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="721" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_306"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="721" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_507"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="722" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_203"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="723" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_277"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="723" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_422"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="723" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_508"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="724" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_307"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="724" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_509"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="724" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_158"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="725" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_423"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="725" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_204"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="726" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_278"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="726" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_424"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="726" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_308"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="726" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_510"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="727" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_511"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="728" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_34"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="728" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_279"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="728" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_425"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="728" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_309"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="729" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_159"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="730" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_426"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="730" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_513"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="731" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_280"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="731" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_310"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="731" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_514"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="732" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_427"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="732" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_206"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="733" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_311"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="733" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_515"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="733" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_21"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="734" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_281"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="734" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_516"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="735" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_429"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="736" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_282"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="736" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_312"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="736" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_517"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="736" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_207"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="737" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_430"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="737" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_518"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="738" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_431"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="738" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_313"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="739" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_283"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="739" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_519"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="739" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_208"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="740" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_314"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="740" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_520"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="741" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_700_284"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 120 117 209"></route></vehicle>
    <vehicle depart="741" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_521"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="742" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_433"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="743" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_315"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="743" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_522"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="743" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_209"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="744" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_285"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="744" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_434"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="744" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_523"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="745" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_435"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="745" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_316"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="746" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_524"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="747" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_286"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="747" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_436"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="747" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_317"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="747" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_525"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="747" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_163"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="747" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_210"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="749" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_287"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="749" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_437"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="749" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_526"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="750" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_438"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="750" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_318"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="750" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_527"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="751" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_528"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="752" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_288"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="752" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_439"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="752" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_319"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="752" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_164"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="753" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_529"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="754" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_440"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="754" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_320"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="754" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_530"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="754" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_212"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="755" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_289"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="756" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_441"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="756" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_531"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="756" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_165"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="757" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_290"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="757" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_442"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="757" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_321"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="757" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_532"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="757" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_92_213"><route edges="13 104 16 37 36 40 41 160 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="759" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_443"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="759" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_322"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="759" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_533"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="760" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_291"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="760" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_534"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="761" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_444"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="761" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_323"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="761" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_166"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="761" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_214"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="762" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_292"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="762" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_2_445"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="764" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_446"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="764" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_324"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="764" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_537"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="764" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_215"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="765" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_8_293"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 134 134b"></route></vehicle>
    <vehicle depart="765" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_167"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="766" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_325"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="767" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_539"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="768" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_294"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="768" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_448"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="768" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_540"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="768" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_22"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="768" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_5_216"><route edges="8 9 211 45 44 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="769" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_449"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="769" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_326"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="770" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_295"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="770" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_541"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="770" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_168"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="771" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_36"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="771" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_2_450"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="771" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_327"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="771" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_542"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="771" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_217"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="773" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_296"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="773" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_451"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="773" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_328"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="774" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_452"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="774" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_544"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="775" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_297"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="775" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_8_218"><route edges="13 104 16 37 36 40 153 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 134 134b"></route></vehicle>
    <vehicle depart="776" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_453"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="776" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_329"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="776" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_545"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="777" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_546"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="778" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_298"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="778" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_454"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="778" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_330"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="778" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_547"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="779" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_170"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="779" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_219"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="780" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_455"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="780" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_331"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="780" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_548"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="781" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_299"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="781" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_456"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="781" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_549"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="782" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_220"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="783" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_300"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="783" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_457"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="783" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_332"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="783" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_550"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="784" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_551"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="784" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_171"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="785" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_458"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="785" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_333"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="786" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_301"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="786" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_459"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="786" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_552"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="786" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_221"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="787" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_334"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="787" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_553"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="788" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_302"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="788" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_460"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="789" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_222"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="790" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_461"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="790" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_335"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="790" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_555"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="791" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_303"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="792" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_7_37"><route edges="131 117 209"></route></vehicle>
    <vehicle depart="792" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_462"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="792" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_336"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="793" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_463"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="793" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_173"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="793" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_223"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="794" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_8_304"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 134 134b"></route></vehicle>
    <vehicle depart="794" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_558"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="795" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_464"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="795" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_337"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="796" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_305"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="796" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_559"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="796" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_224"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="797" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_465"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="797" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_338"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="797" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_560"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="797" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_174"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="798" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_561"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="799" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_306"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="799" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_339"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="800" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_562"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="801" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_563"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="802" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_307"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="802" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_340"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="803" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_564"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="803" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_23"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="803" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_226"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="804" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_308"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="804" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_469"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="804" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_341"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="804" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_565"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="805" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_470"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="806" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_342"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="806" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_566"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="807" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_309"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="807" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_471"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="807" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_567"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="807" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_176"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="807" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_227"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="808" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_568"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="809" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_310"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="809" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_472"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="809" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_343"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="810" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_473"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="810" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_569"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="811" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_344"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="811" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_570"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="811" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_228"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="812" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_311"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="812" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_474"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="813" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_345"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="813" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_571"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="814" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_38"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="814" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_475"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="814" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_572"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="814" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_229"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="815" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_312"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="815" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_573"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="816" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_476"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="816" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_1_346"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="816" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_178"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="817" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_313"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="817" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_477"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="817" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_574"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="818" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_347"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="818" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_575"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="818" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_230"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="819" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_478"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="820" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_314"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="820" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_348"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="820" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_179"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="821" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_479"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="821" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_577"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="821" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_231"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="822" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_315"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="822" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_5_480"><route edges="210 43[0] 118 65 200 60"></route></vehicle>
    <vehicle depart="823" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_349"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="823" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_578"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="824" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_481"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="824" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_73_579"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="825" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_316"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="825" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_350"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="825" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_580"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="825" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_232"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="826" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_482"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="827" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_581"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="828" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_317"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="828" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_483"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="828" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_351"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="828" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_582"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="828" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_233"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="830" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_318"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="830" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_352"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="830" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_583"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="830" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_181"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="831" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_485"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="831" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_584"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="832" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_353"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="832" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_234"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="833" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_319"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="833" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_486"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="833" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_585"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="834" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_487"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="834" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_586"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="834" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_182"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="835" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_320"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="835" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_354"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="835" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_587"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="836" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_488"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="837" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_355"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="837" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_588"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="838" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_321"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="838" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_489"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="838" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_589"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="838" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Turati_3_24"><route edges="195 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="839" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_1_356"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="839" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_183"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="839" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_236"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="840" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_490"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="840" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_590"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="841" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_322"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="841" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_491"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="841" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_591"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="842" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_357"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="843" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_323"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="843" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_492"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="843" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_592"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="843" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_184"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="843" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_237"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="844" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_358"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="844" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_593"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="845" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_493"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="845" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_594"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="846" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_324"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="846" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_494"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="846" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_359"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="846" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_238"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="847" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_595"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="848" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_596"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="848" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_185"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="849" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_325"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="849" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_360"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="850" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_2_496"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="850" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_597"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="851" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_326"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="851" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_361"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="851" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_598"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="852" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_497"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="852" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_186"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="853" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_498"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="853" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_362"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="853" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_599"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="853" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_240"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="854" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_327"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="854" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_600"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="855" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_499"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="855" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_601"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="856" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_328"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="856" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_363"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="857" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_500"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="857" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_602"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="857" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_241"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="858" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_364"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="858" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_603"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="859" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_329"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="860" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_502"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="860" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_604"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="860" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_2_242"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="861" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_365"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="861" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_605"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="862" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_330"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="862" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_503"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="862" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_606"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="863" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_366"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="864" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_331"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="864" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_504"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="864" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_607"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="865" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_367"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="867" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_332"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="867" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_1_506"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="867" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_609"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="867" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_244"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="868" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_368"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="869" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_333"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="869" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_507"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="870" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_508"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="870" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_369"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="870" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_611"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="871" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_612"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="871" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_245"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="872" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_334"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="872" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_509"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="872" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_370"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="872" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_613"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="873" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_25"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="874" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_510"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="874" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_614"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="875" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_335"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="875" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_371"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="875" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_615"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="875" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_191"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="875" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_246"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="876" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_511"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="877" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_336"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="877" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_512"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="877" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_372"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="877" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_616"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="878" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_41"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="878" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_247"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="879" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_513"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="879" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_373"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="880" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_337"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="880" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_618"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="881" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_514"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="881" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_619"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="882" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_515"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="882" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_374"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="882" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_620"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="882" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_248"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="883" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_338"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="884" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_516"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="884" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_375"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="884" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_621"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="885" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_339"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="885" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_622"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="885" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_193"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="885" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_249"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="886" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_517"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="887" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_376"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="887" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_623"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="888" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_340"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="888" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_518"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="888" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_624"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="889" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_519"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="889" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_377"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="889" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_250"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="890" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_341"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="890" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_625"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="891" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_378"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="891" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_626"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="892" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_627"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="892" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_251"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="893" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_342"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="893" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_521"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="894" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_379"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="894" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_628"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="894" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_195"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="895" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_629"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="896" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_343"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="896" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_380"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="896" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_252"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="897" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_630"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="898" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_344"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="898" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_524"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="898" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_381"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="898" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_631"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="898" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_196"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="899" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_7_42"><route edges="131 117 209"></route></vehicle>
    <vehicle depart="900" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_525"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="900" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_253"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="901" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_345"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="901" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_526"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="901" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_382"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="901" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_633"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="902" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_634"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="903" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_346"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="903" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_527"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="903" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_383"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="903" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_197"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="903" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_254"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="904" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_635"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="905" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_528"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="905" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_384"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="905" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_636"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="906" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_347"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="906" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_529"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="907" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_637"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="907" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_5_255"><route edges="8 9 211 45 44 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="908" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_530"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="908" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_385"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="908" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_638"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="909" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_348"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="909" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_639"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="910" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_531"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="910" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_386"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="910" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_256"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="911" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_349"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="911" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_640"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="912" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_532"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="912" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_387"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="912" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_641"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="913" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_533"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="914" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_350"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="914" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_642"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="914" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_257"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="915" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_534"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="915" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_388"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="915" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_643"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="916" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_351"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="917" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_535"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="917" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_389"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="918" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_536"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="919" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_352"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="919" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_646"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="920" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_390"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="921" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_647"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="921" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_201"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="921" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_259"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="922" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_353"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="922" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_538"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="922" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_391"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="922" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_648"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="924" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_354"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="924" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_539"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="924" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_392"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="924" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_649"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="924" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_260"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="925" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_650"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="926" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_202"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="927" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_355"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="927" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_541"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="927" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_393"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="927" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_651"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="928" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_652"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="928" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_261"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="929" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_542"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="929" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_394"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="929" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_653"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="930" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_356"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="930" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_2_543"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="930" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_73_203"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="931" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_395"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="931" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_654"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="932" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_357"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="932" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_544"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="932" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_655"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="932" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_262"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="934" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_545"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="934" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_396"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="934" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_656"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="935" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_358"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="935" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_657"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="935" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_204"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="936" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_546"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="936" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_397"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="937" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_359"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="937" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_547"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="937" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_658"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="938" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_398"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="938" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_659"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="939" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_548"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="939" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_660"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="940" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_360"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="941" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_549"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="941" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_399"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="941" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_661"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="942" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_44"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="942" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_550"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="942" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_662"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="943" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_361"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="943" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_400"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="943" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_9_27"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="944" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_551"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="944" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_663"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="944" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_206"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="945" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_362"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="945" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_664"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="946" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_552"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="946" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_401"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="946" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_665"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="946" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_266"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="948" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_363"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="948" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_402"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="948" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_666"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="949" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_554"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="949" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_667"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="949" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_207"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="949" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_267"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="950" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_364"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="950" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_403"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="951" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_555"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="951" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_668"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="952" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_80_669"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="953" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_365"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="953" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_556"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="953" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_404"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="953" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_268"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="954" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_557"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="954" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_670"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="955" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_405"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="955" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_671"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="956" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_366"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="956" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_558"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="956" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_672"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="957" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_406"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="958" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_367"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="958" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_559"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="958" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_673"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="959" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_80_674"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="960" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_560"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="960" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_407"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="960" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_270"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="961" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_368"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="961" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_561"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="961" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_675"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="962" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_408"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="962" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_676"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="963" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_562"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="963" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_210"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="964" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_7_45"><route edges="131 117 209"></route></vehicle>
    <vehicle depart="964" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_369"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="964" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_409"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="964" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_677"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="964" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_271"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="965" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_563"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="965" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_678"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="966" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_370"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="966" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_564"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="966" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_679"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="967" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_410"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="967" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_211"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="967" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_272"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="968" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_565"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="968" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_680"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="969" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_371"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="969" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_411"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="969" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_681"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="970" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_566"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="971" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_412"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="971" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_682"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="971" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_273"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="972" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_567"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="972" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_683"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="972" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_212"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="973" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_568"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="974" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_373"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="974" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_413"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="974" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_684"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="975" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_569"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="975" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_685"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="976" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_414"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="976" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_686"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="977" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_374"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="977" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_570"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="978" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_571"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="978" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_687"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="978" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_9_28"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="978" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_114_275"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="979" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_375"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="979" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_415"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="979" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_688"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="980" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_572"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="981" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_416"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="981" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_689"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="982" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_376"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="982" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_573"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="982" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_690"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="983" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_417"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="984" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_377"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="984" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_574"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="984" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_691"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="985" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_7_46"><route edges="131 117 209"></route></vehicle>
    <vehicle depart="985" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_575"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="985" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_692"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="985" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_215"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="985" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_9_277"><route edges="13 104 16 37 36 40 153 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="986" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_418"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="986" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_693"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="987" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_378"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="987" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_576"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="988" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_419"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="988" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_694"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="988" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_278"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="989" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_577"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="989" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_695"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="990" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_379"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="990" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_578"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="990" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_420"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="990" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_216"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="991" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_696"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="992" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_380"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="992" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_579"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="992" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_697"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="992" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_9_279"><route edges="13 104 16 37 36 40 153 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="993" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_421"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="993" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_698"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="994" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_580"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="995" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_381"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="995" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_422"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="995" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_699"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="996" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_581"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="996" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_700"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="996" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_280"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="997" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_382"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="997" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_582"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="997" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_423"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="999" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_583"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="999" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_218"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1000" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_383"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1000" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_424"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1001" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_584"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1001" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_703"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1002" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_585"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1002" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_425"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1002" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_704"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="1003" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_384"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1003" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_705"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1004" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_586"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1004" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_426"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1004" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_219"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1005" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_385"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="1005" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_706"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1006" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_587"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1006" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_707"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1007" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_7_47"><route edges="131 117 209"></route></vehicle>
    <vehicle depart="1007" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_427"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1008" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_386"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1008" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_588"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1008" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_708"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1008" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_220"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="1009" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_589"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1009" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_428"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1009" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_709"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1010" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_284"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1011" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_387"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1011" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_710"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1012" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_429"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1012" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_711"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1013" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_388"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1013" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_591"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1013" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_712"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1013" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_221"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="1014" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_592"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1014" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_430"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1015" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_713"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1016" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_389"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1016" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_593"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1016" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_431"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1016" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_714"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1017" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_286"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1018" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_390"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="1018" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_594"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1018" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_715"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1018" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_222"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="1019" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_432"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1019" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_716"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1020" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_595"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1020" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_93_287"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1021" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_391"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1021" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_596"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1021" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_433"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1021" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_717"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1022" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_718"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1022" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_223"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="1023" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_597"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1023" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_1_434"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1024" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_392"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1024" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_288"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1025" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_598"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1025" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_720"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1026" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_393"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1026" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_599"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1026" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_435"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1026" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_721"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1027" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_224"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1028" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_5_48"><route edges="131 65 200 60"></route></vehicle>
    <vehicle depart="1028" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_600"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1028" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_436"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1028" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_722"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1028" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_289"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1029" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_394"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1029" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_723"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1030" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_601"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1030" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_437"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1031" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_395"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1031" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_724"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1031" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_2_290"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1032" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_602"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1032" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_725"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1033" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_603"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1033" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_438"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1034" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_396"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1035" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_604"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1035" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_439"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1035" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_727"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1035" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_291"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1036" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_728"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1037" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_397"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1037" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_605"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1038" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_606"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1038" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_440"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1038" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_292"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1039" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_398"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1039" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_730"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1040" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_607"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1040" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_441"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1040" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_731"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1042" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_399"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1042" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_608"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1042" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_442"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1042" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_732"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1042" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_293"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1043" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_733"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1044" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_400"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1044" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_609"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1045" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_443"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1045" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_734"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1045" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_228"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="1045" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_294"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1047" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_401"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1047" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_611"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1047" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_444"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1048" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_736"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1048" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_30"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1049" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_612"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1049" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_445"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1049" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_737"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1049" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_295"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1050" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_5_49"><route edges="131 65 200 60"></route></vehicle>
    <vehicle depart="1050" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_402"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1050" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_613"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1050" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_738"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1052" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_403"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1052" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_614"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1052" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_446"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1052" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_739"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1052" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_296"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1054" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_615"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1054" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_447"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1054" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_230"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1055" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_404"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1055" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_741"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1056" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_616"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1056" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_448"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1056" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_742"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1056" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_297"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1057" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_617"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1058" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_405"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1058" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_743"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1059" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_618"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1059" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_449"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1059" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_744"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1059" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_73_231"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1060" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_406"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1060" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_745"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1060" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_298"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1061" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_619"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1061" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_450"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1062" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_620"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1062" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_746"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1063" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_407"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1063" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_1_451"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1063" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_80_747"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="1063" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_232"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1063" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_299"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1064" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_621"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1065" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_408"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1065" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_748"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1066" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_622"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1066" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_452"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1066" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_749"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1067" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_300"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1068" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_409"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1068" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_623"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1068" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_453"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1068" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_750"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1068" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_233"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="1069" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_624"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1070" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_11_752"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1070" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_301"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1071" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_50"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1071" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_410"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1071" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_625"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1071" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_454"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1072" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_753"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1073" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_411"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1073" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_626"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1073" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_455"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1073" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_754"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1074" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_627"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1074" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_5_302"><route edges="8 9 211 45 44 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1075" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_456"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1075" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_755"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1076" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_412"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1076" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_628"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1076" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_756"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1077" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_82_235"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 134 134b"></route></vehicle>
    <vehicle depart="1077" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_303"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1078" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_413"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1078" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_629"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1078" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_457"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1078" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_757"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1080" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_630"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1080" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_458"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1080" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_759"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1081" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_414"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1081" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_631"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1081" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_304"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1082" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_459"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1082" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_236"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1083" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_632"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1083" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_761"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1083" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_10_31"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1084" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_415"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1084" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_305"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1085" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_633"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1085" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_460"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1085" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_762"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1086" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_416"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1086" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_634"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1086" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_763"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1086" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_237"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1087" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_461"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1087" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_764"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1088" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_9_306"><route edges="13 104 16 37 36 40 153 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1089" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_417"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1089" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_462"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1089" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_765"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1090" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_636"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1090" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_766"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1092" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_418"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1092" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_637"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1092" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_463"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1092" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_767"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1092" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_307"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1093" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_638"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1093" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_768"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1094" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_419"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1094" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_464"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1095" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_639"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1095" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_769"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1095" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_2_308"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1096" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_465"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1096" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_770"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1097" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_420"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1097" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_640"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1097" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_771"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1098" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_641"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1099" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_421"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1099" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_466"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1099" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_772"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1100" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_642"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1100" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_773"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1101" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_467"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1102" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_422"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1102" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_2_643"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1102" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_774"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1102" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_93_310"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1103" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_775"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1104" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_644"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1104" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_468"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1105" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_423"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1105" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_645"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1105" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_241"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="1106" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_469"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1106" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_777"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1106" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_311"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1107" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_424"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1107" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_646"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1107" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_778"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1108" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_470"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1109" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_647"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1109" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_779"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1109" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_73_242"><route edges="224[0] 224[1] 181 18 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1109" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_312"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1110" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_425"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1110" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_648"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1110" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_780"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1111" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_471"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1112" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_426"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1113" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_472"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1113" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_782"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1113" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_313"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1114" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_2_52"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1114" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_243"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1115" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_427"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1115" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_473"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1115" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_783"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1116" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_651"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1116" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_314"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1117" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_652"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1117" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_785"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1118" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_428"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1118" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_474"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1118" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Turati_3_32"><route edges="195 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1118" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_244"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1119" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_653"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1119" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_786"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1120" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_429"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1120" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_475"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1120" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_787"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1120" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_315"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1121" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_654"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1122" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_655"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1122" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_476"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1122" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_788"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1123" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_430"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="1123" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_789"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1123" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_245"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="1124" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_656"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1124" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_316"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1125" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_431"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="1125" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_477"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1125" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_790"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1126" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_657"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1126" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_791"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1127" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_478"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1127" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_317"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1128" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_432"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1128" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_658"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1128" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_246"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="1129" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_659"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1129" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_793"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1130" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_479"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1130" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_794"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1131" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_433"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1131" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_660"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1131" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_318"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1132" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_480"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1132" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_795"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1132" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_247"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="1133" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_434"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1133" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_661"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1133" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_73_796"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1134" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_662"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1134" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_481"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1134" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_797"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1134" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_113_319"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 74 72[1] 69 161 122 1b 1 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1135" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Audinot_7_53"><route edges="131 117 209"></route></vehicle>
    <vehicle depart="1136" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_663"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1136" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_798"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1137" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_482"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1137" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_799"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1137" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_248"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1138" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_664"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1139" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_436"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1139" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_483"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1140" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_665"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1140" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_801"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1141" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_3_437"><route edges="78[0] 56a m1 21b 103 14"></route></vehicle>
    <vehicle depart="1141" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_666"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1141" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_484"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1141" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_321"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1143" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_667"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1143" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_803"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1144" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_438"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1144" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_1_485"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1144" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_804"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1145" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_668"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1145" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_322"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1146" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_439"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1146" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_669"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1146" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_486"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1146" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_805"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1146" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_250"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1147" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_806"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1148" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_487"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1149" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_440"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1149" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_807"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1149" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_323"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1150" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_671"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1150" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_808"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1151" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_488"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1151" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_251"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="1152" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_809"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1153" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_673"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1153" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_489"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1153" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_810"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1153" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_9_33"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1154" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_442"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1154" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_811"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1155" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_674"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1155" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_490"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1155" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_252"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1156" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_812"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1156" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_325"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1157" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_3_54"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1157" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_443"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1157" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_675"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1157" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_813"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1158" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_676"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1158" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_491"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1159" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_444"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1159" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_72_814"><route edges="85 67 80 127 77[1][0] 77ab 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1159" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_12_326"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1160" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_677"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1160" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_492"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1160" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_815"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1160" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_32_253"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1162" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_445"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1162" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_678"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1162" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_816"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1163" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_1_493"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1163" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_817"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1164" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_679"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1164" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_818"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1164" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_254"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1165" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_446"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1165" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_680"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1165" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_494"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1166" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_819"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1166" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_328"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1167" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_447"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1167" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_12_681"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1167" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_495"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1167" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_820"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1169" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_682"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1169" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_821"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1169" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_1_255"><route edges="224[0] 224[1] 181 18 17 71 86"></route></vehicle>
    <vehicle depart="1170" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_448"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1170" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_683"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1170" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_2_496"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1170" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_822"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1170" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_94_329"><route edges="13 104 24 22 59 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 171 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1171" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_823"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1172" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_684"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1172" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_497"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1173" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_449"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1173" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_824"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1173" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_330"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1174" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_685"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1174" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_498"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1174" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_825"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1175" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_450"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1176" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_686"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1177" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_687"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1177" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_499"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1177" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_827"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1177" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_331"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1178" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Audinot_12_55"><route edges="131 65 57[0] 57[1] 62 159 42 39 35 38 15 24 22 59 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1178" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_451"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1178" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_257"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1179" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_688"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1179" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_500"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1179" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_10_828"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1180" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_452"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1180" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_829"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1181" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_689"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1181" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_501"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1181" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_12_830"><route edges="85 84 180 136"></route></vehicle>
    <vehicle depart="1181" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_332"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1182" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_690"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1183" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_453"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1183" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_831"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1183" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_258"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1184" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_691"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1184" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_502"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1184" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_832"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1184" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_333"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1186" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_1_454"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1186" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_692"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1186" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_503"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1186" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_71_833"><route edges="85 72[0] 72[1] 69 161 122 3 2 202 34 113 209"></route></vehicle>
    <vehicle depart="1187" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_3_834"><route edges="85 67 80 127 77[1][0] 77ab 77bc 21a 21b 103 14"></route></vehicle>
    <vehicle depart="1187" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_2_259"><route edges="224[0] 224[1] 181 18 17 71 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1188" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_455"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1188" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_2_693"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 50 19 22 59 53cd 53[0] 53[1][0] 53[1][1][0] 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1188" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_504"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1188" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Turati_11_34"><route edges="195 61 58[0] 58[1] 66 119 116 46 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1188" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_334"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1189" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_694"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1190" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_836"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1191" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_200_456"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1191" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_695"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1191" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_7_505"><route edges="203[0] 203[1] 203[1]b 202 34 113 209"></route></vehicle>
    <vehicle depart="1191" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_7_335"><route edges="8 9 211 45 206 32 40 41 160 61 58[0] 58[1] 66 117 209"></route></vehicle>
    <vehicle depart="1192" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Vittorio_Veneto_10_260"><route edges="224[0] 224[1] 181 18 69 161 122 1b 1 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1193" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_50_457"><route edges="78[0] 56a m1 21b 103 16 37 36 40 41 160 61 58[0] 58[1] 200 60"></route></vehicle>
    <vehicle depart="1193" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_10_696"><route edges="210 43[0] 43[1] 201 201c 204a[0] 204b[0] 204[1][0] 204[1][1]"></route></vehicle>
    <vehicle depart="1193" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_506"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1194" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_11_697"><route edges="210 43[0] 43[1] 201 201c 204a[0] 124 114"></route></vehicle>
    <vehicle depart="1194" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_5_839"><route edges="85 72[0] 72[1] 69 161 194 91 186 109[0] 109[1][0]+20003 109[1][1] 120 65 200 60"></route></vehicle>
    <vehicle depart="1196" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_12_458"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 53[1][0] 79 68 11 84 180 136"></route></vehicle>
    <vehicle depart="1196" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Pepoli_8_698"><route edges="210 43[0] 43[1] 134 134b"></route></vehicle>
    <vehicle depart="1196" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Silvani_11_507"><route edges="203[0] 114"></route></vehicle>
    <vehicle depart="1196" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_840"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
    <vehicle depart="1197" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_9_841"><route edges="85 72[0] 72[1] 69 161 122 1b 1 204a[0] 204b[0] 54"></route></vehicle>
    <vehicle depart="1198" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Pepoli_3_699"><route edges="210 43[0] 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1198" departPos="0" departLane="best" arrivalPos="-1" type="ignoring" id="Silvani_3_508"><route edges="203[0] 203[1] 203[1]b 202 34 113 118 65 57[0] 57[1] 62 159 42 39 35 38 15 14"></route></vehicle>
    <vehicle depart="1198" departPos="0" departLane="best" arrivalPos="-1" type="private" id="XXI_Aprile_1_337"><route edges="13 104 24 22 59 53cd 53[0] 53[1][0] 79 68 11 86"></route></vehicle>
    <vehicle depart="1199" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Costa_70_459"><route edges="78[0] 56a 56b 77bc 77cd 53cd 53[0] 78[1][1] 189[0] 189[1][0]+20000 189[1][1] 188 87[0] 20001+87[1][0] 87[1][1] m90 89[0] 20002+89[1][0] 89[1][1] 91 186 109[0] 109[1][0]+20003 109[1][1] 116 46 113 209"></route></vehicle>
    <vehicle depart="1199" departPos="0" departLane="best" arrivalPos="-1" type="private" id="Togliatti_2_842"><route edges="85 67 80 127 77[1][0] 77[1][1]"></route></vehicle>
</routes>
