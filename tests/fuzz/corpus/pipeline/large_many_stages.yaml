hanimkit: 1
name: large
description: many stages, inputs and outputs
inputs:
  in000: {required: true, help: "input 0"}
  in001: {required: false, help: "input 1"}
  in002: {required: false, help: "input 2"}
  in003: {required: true, help: "input 3"}
  in004: {required: false, help: "input 4"}
  in005: {required: false, help: "input 5"}
  in006: {required: true, help: "input 6"}
  in007: {required: false, help: "input 7"}
  in008: {required: false, help: "input 8"}
  in009: {required: true, help: "input 9"}
  in010: {required: false, help: "input 10"}
  in011: {required: false, help: "input 11"}
  in012: {required: true, help: "input 12"}
  in013: {required: false, help: "input 13"}
  in014: {required: false, help: "input 14"}
  in015: {required: true, help: "input 15"}
  in016: {required: false, help: "input 16"}
  in017: {required: false, help: "input 17"}
  in018: {required: true, help: "input 18"}
  in019: {required: false, help: "input 19"}
  in020: {required: false, help: "input 20"}
  in021: {required: true, help: "input 21"}
  in022: {required: false, help: "input 22"}
  in023: {required: false, help: "input 23"}
  in024: {required: true, help: "input 24"}
  in025: {required: false, help: "input 25"}
  in026: {required: false, help: "input 26"}
  in027: {required: true, help: "input 27"}
  in028: {required: false, help: "input 28"}
  in029: {required: false, help: "input 29"}
  in030: {required: true, help: "input 30"}
  in031: {required: false, help: "input 31"}
  in032: {required: false, help: "input 32"}
  in033: {required: true, help: "input 33"}
  in034: {required: false, help: "input 34"}
  in035: {required: false, help: "input 35"}
  in036: {required: true, help: "input 36"}
  in037: {required: false, help: "input 37"}
  in038: {required: false, help: "input 38"}
  in039: {required: true, help: "input 39"}
  in040: {required: false, help: "input 40"}
  in041: {required: false, help: "input 41"}
  in042: {required: true, help: "input 42"}
  in043: {required: false, help: "input 43"}
  in044: {required: false, help: "input 44"}
  in045: {required: true, help: "input 45"}
  in046: {required: false, help: "input 46"}
  in047: {required: false, help: "input 47"}
  in048: {required: true, help: "input 48"}
  in049: {required: false, help: "input 49"}
  in050: {required: false, help: "input 50"}
  in051: {required: true, help: "input 51"}
  in052: {required: false, help: "input 52"}
  in053: {required: false, help: "input 53"}
  in054: {required: true, help: "input 54"}
  in055: {required: false, help: "input 55"}
  in056: {required: false, help: "input 56"}
  in057: {required: true, help: "input 57"}
  in058: {required: false, help: "input 58"}
  in059: {required: false, help: "input 59"}
  in060: {required: true, help: "input 60"}
  in061: {required: false, help: "input 61"}
  in062: {required: false, help: "input 62"}
  in063: {required: true, help: "input 63"}
  in064: {required: false, help: "input 64"}
  in065: {required: false, help: "input 65"}
  in066: {required: true, help: "input 66"}
  in067: {required: false, help: "input 67"}
  in068: {required: false, help: "input 68"}
  in069: {required: true, help: "input 69"}
  in070: {required: false, help: "input 70"}
  in071: {required: false, help: "input 71"}
  in072: {required: true, help: "input 72"}
  in073: {required: false, help: "input 73"}
  in074: {required: false, help: "input 74"}
  in075: {required: true, help: "input 75"}
  in076: {required: false, help: "input 76"}
  in077: {required: false, help: "input 77"}
  in078: {required: true, help: "input 78"}
  in079: {required: false, help: "input 79"}
  in080: {required: false, help: "input 80"}
  in081: {required: true, help: "input 81"}
  in082: {required: false, help: "input 82"}
  in083: {required: false, help: "input 83"}
  in084: {required: true, help: "input 84"}
  in085: {required: false, help: "input 85"}
  in086: {required: false, help: "input 86"}
  in087: {required: true, help: "input 87"}
  in088: {required: false, help: "input 88"}
  in089: {required: false, help: "input 89"}
  in090: {required: true, help: "input 90"}
  in091: {required: false, help: "input 91"}
  in092: {required: false, help: "input 92"}
  in093: {required: true, help: "input 93"}
  in094: {required: false, help: "input 94"}
  in095: {required: false, help: "input 95"}
  in096: {required: true, help: "input 96"}
  in097: {required: false, help: "input 97"}
  in098: {required: false, help: "input 98"}
  in099: {required: true, help: "input 99"}
  in100: {required: false, help: "input 100"}
  in101: {required: false, help: "input 101"}
  in102: {required: true, help: "input 102"}
  in103: {required: false, help: "input 103"}
  in104: {required: false, help: "input 104"}
  in105: {required: true, help: "input 105"}
  in106: {required: false, help: "input 106"}
  in107: {required: false, help: "input 107"}
  in108: {required: true, help: "input 108"}
  in109: {required: false, help: "input 109"}
  in110: {required: false, help: "input 110"}
  in111: {required: true, help: "input 111"}
  in112: {required: false, help: "input 112"}
  in113: {required: false, help: "input 113"}
  in114: {required: true, help: "input 114"}
  in115: {required: false, help: "input 115"}
  in116: {required: false, help: "input 116"}
  in117: {required: true, help: "input 117"}
  in118: {required: false, help: "input 118"}
  in119: {required: false, help: "input 119"}
  in120: {required: true, help: "input 120"}
  in121: {required: false, help: "input 121"}
  in122: {required: false, help: "input 122"}
  in123: {required: true, help: "input 123"}
  in124: {required: false, help: "input 124"}
  in125: {required: false, help: "input 125"}
  in126: {required: true, help: "input 126"}
  in127: {required: false, help: "input 127"}
  in128: {required: false, help: "input 128"}
  in129: {required: true, help: "input 129"}
  in130: {required: false, help: "input 130"}
  in131: {required: false, help: "input 131"}
  in132: {required: true, help: "input 132"}
  in133: {required: false, help: "input 133"}
  in134: {required: false, help: "input 134"}
  in135: {required: true, help: "input 135"}
  in136: {required: false, help: "input 136"}
  in137: {required: false, help: "input 137"}
  in138: {required: true, help: "input 138"}
  in139: {required: false, help: "input 139"}
  in140: {required: false, help: "input 140"}
  in141: {required: true, help: "input 141"}
  in142: {required: false, help: "input 142"}
  in143: {required: false, help: "input 143"}
  in144: {required: true, help: "input 144"}
  in145: {required: false, help: "input 145"}
  in146: {required: false, help: "input 146"}
  in147: {required: true, help: "input 147"}
  in148: {required: false, help: "input 148"}
  in149: {required: false, help: "input 149"}
  in150: {required: true, help: "input 150"}
  in151: {required: false, help: "input 151"}
  in152: {required: false, help: "input 152"}
  in153: {required: true, help: "input 153"}
  in154: {required: false, help: "input 154"}
  in155: {required: false, help: "input 155"}
  in156: {required: true, help: "input 156"}
  in157: {required: false, help: "input 157"}
  in158: {required: false, help: "input 158"}
  in159: {required: true, help: "input 159"}
  in160: {required: false, help: "input 160"}
  in161: {required: false, help: "input 161"}
  in162: {required: true, help: "input 162"}
  in163: {required: false, help: "input 163"}
  in164: {required: false, help: "input 164"}
  in165: {required: true, help: "input 165"}
  in166: {required: false, help: "input 166"}
  in167: {required: false, help: "input 167"}
  in168: {required: true, help: "input 168"}
  in169: {required: false, help: "input 169"}
  in170: {required: false, help: "input 170"}
  in171: {required: true, help: "input 171"}
  in172: {required: false, help: "input 172"}
  in173: {required: false, help: "input 173"}
  in174: {required: true, help: "input 174"}
  in175: {required: false, help: "input 175"}
  in176: {required: false, help: "input 176"}
  in177: {required: true, help: "input 177"}
  in178: {required: false, help: "input 178"}
  in179: {required: false, help: "input 179"}
  in180: {required: true, help: "input 180"}
  in181: {required: false, help: "input 181"}
  in182: {required: false, help: "input 182"}
  in183: {required: true, help: "input 183"}
  in184: {required: false, help: "input 184"}
  in185: {required: false, help: "input 185"}
  in186: {required: true, help: "input 186"}
  in187: {required: false, help: "input 187"}
  in188: {required: false, help: "input 188"}
  in189: {required: true, help: "input 189"}
  in190: {required: false, help: "input 190"}
  in191: {required: false, help: "input 191"}
  in192: {required: true, help: "input 192"}
  in193: {required: false, help: "input 193"}
  in194: {required: false, help: "input 194"}
  in195: {required: true, help: "input 195"}
  in196: {required: false, help: "input 196"}
  in197: {required: false, help: "input 197"}
  in198: {required: true, help: "input 198"}
  in199: {required: false, help: "input 199"}
  in200: {required: false, help: "input 200"}
  in201: {required: true, help: "input 201"}
  in202: {required: false, help: "input 202"}
  in203: {required: false, help: "input 203"}
  in204: {required: true, help: "input 204"}
  in205: {required: false, help: "input 205"}
  in206: {required: false, help: "input 206"}
  in207: {required: true, help: "input 207"}
  in208: {required: false, help: "input 208"}
  in209: {required: false, help: "input 209"}
  in210: {required: true, help: "input 210"}
  in211: {required: false, help: "input 211"}
  in212: {required: false, help: "input 212"}
  in213: {required: true, help: "input 213"}
  in214: {required: false, help: "input 214"}
  in215: {required: false, help: "input 215"}
  in216: {required: true, help: "input 216"}
  in217: {required: false, help: "input 217"}
  in218: {required: false, help: "input 218"}
  in219: {required: true, help: "input 219"}
  in220: {required: false, help: "input 220"}
  in221: {required: false, help: "input 221"}
  in222: {required: true, help: "input 222"}
  in223: {required: false, help: "input 223"}
  in224: {required: false, help: "input 224"}
  in225: {required: true, help: "input 225"}
  in226: {required: false, help: "input 226"}
  in227: {required: false, help: "input 227"}
  in228: {required: true, help: "input 228"}
  in229: {required: false, help: "input 229"}
  in230: {required: false, help: "input 230"}
  in231: {required: true, help: "input 231"}
  in232: {required: false, help: "input 232"}
  in233: {required: false, help: "input 233"}
  in234: {required: true, help: "input 234"}
  in235: {required: false, help: "input 235"}
  in236: {required: false, help: "input 236"}
  in237: {required: true, help: "input 237"}
  in238: {required: false, help: "input 238"}
  in239: {required: false, help: "input 239"}
  in240: {required: true, help: "input 240"}
  in241: {required: false, help: "input 241"}
  in242: {required: false, help: "input 242"}
  in243: {required: true, help: "input 243"}
  in244: {required: false, help: "input 244"}
  in245: {required: false, help: "input 245"}
  in246: {required: true, help: "input 246"}
  in247: {required: false, help: "input 247"}
  in248: {required: false, help: "input 248"}
  in249: {required: true, help: "input 249"}
  in250: {required: false, help: "input 250"}
  in251: {required: false, help: "input 251"}
  in252: {required: true, help: "input 252"}
  in253: {required: false, help: "input 253"}
  in254: {required: false, help: "input 254"}
  in255: {required: true, help: "input 255"}
  in256: {required: false, help: "input 256"}
  in257: {required: false, help: "input 257"}
  in258: {required: true, help: "input 258"}
  in259: {required: false, help: "input 259"}
  in260: {required: false, help: "input 260"}
  in261: {required: true, help: "input 261"}
  in262: {required: false, help: "input 262"}
  in263: {required: false, help: "input 263"}
  in264: {required: true, help: "input 264"}
  in265: {required: false, help: "input 265"}
  in266: {required: false, help: "input 266"}
  in267: {required: true, help: "input 267"}
  in268: {required: false, help: "input 268"}
  in269: {required: false, help: "input 269"}
  in270: {required: true, help: "input 270"}
  in271: {required: false, help: "input 271"}
  in272: {required: false, help: "input 272"}
  in273: {required: true, help: "input 273"}
  in274: {required: false, help: "input 274"}
  in275: {required: false, help: "input 275"}
  in276: {required: true, help: "input 276"}
  in277: {required: false, help: "input 277"}
  in278: {required: false, help: "input 278"}
  in279: {required: true, help: "input 279"}
  in280: {required: false, help: "input 280"}
  in281: {required: false, help: "input 281"}
  in282: {required: true, help: "input 282"}
  in283: {required: false, help: "input 283"}
  in284: {required: false, help: "input 284"}
  in285: {required: true, help: "input 285"}
  in286: {required: false, help: "input 286"}
  in287: {required: false, help: "input 287"}
  in288: {required: true, help: "input 288"}
  in289: {required: false, help: "input 289"}
  in290: {required: false, help: "input 290"}
  in291: {required: true, help: "input 291"}
  in292: {required: false, help: "input 292"}
  in293: {required: false, help: "input 293"}
  in294: {required: true, help: "input 294"}
  in295: {required: false, help: "input 295"}
  in296: {required: false, help: "input 296"}
  in297: {required: true, help: "input 297"}
  in298: {required: false, help: "input 298"}
  in299: {required: false, help: "input 299"}
outputs:
  out000: o000.ply
  out001: o001.ply
  out002: o002.ply
  out003: o003.ply
  out004: o004.ply
  out005: o005.ply
  out006: o006.ply
  out007: o007.ply
  out008: o008.ply
  out009: o009.ply
  out010: o010.ply
  out011: o011.ply
  out012: o012.ply
  out013: o013.ply
  out014: o014.ply
  out015: o015.ply
  out016: o016.ply
  out017: o017.ply
  out018: o018.ply
  out019: o019.ply
  out020: o020.ply
  out021: o021.ply
  out022: o022.ply
  out023: o023.ply
  out024: o024.ply
  out025: o025.ply
  out026: o026.ply
  out027: o027.ply
  out028: o028.ply
  out029: o029.ply
  out030: o030.ply
  out031: o031.ply
  out032: o032.ply
  out033: o033.ply
  out034: o034.ply
  out035: o035.ply
  out036: o036.ply
  out037: o037.ply
  out038: o038.ply
  out039: o039.ply
  out040: o040.ply
  out041: o041.ply
  out042: o042.ply
  out043: o043.ply
  out044: o044.ply
  out045: o045.ply
  out046: o046.ply
  out047: o047.ply
  out048: o048.ply
  out049: o049.ply
  out050: o050.ply
  out051: o051.ply
  out052: o052.ply
  out053: o053.ply
  out054: o054.ply
  out055: o055.ply
  out056: o056.ply
  out057: o057.ply
  out058: o058.ply
  out059: o059.ply
  out060: o060.ply
  out061: o061.ply
  out062: o062.ply
  out063: o063.ply
  out064: o064.ply
  out065: o065.ply
  out066: o066.ply
  out067: o067.ply
  out068: o068.ply
  out069: o069.ply
  out070: o070.ply
  out071: o071.ply
  out072: o072.ply
  out073: o073.ply
  out074: o074.ply
  out075: o075.ply
  out076: o076.ply
  out077: o077.ply
  out078: o078.ply
  out079: o079.ply
  out080: o080.ply
  out081: o081.ply
  out082: o082.ply
  out083: o083.ply
  out084: o084.ply
  out085: o085.ply
  out086: o086.ply
  out087: o087.ply
  out088: o088.ply
  out089: o089.ply
  out090: o090.ply
  out091: o091.ply
  out092: o092.ply
  out093: o093.ply
  out094: o094.ply
  out095: o095.ply
  out096: o096.ply
  out097: o097.ply
  out098: o098.ply
  out099: o099.ply
  out100: o100.ply
  out101: o101.ply
  out102: o102.ply
  out103: o103.ply
  out104: o104.ply
  out105: o105.ply
  out106: o106.ply
  out107: o107.ply
  out108: o108.ply
  out109: o109.ply
  out110: o110.ply
  out111: o111.ply
  out112: o112.ply
  out113: o113.ply
  out114: o114.ply
  out115: o115.ply
  out116: o116.ply
  out117: o117.ply
  out118: o118.ply
  out119: o119.ply
  out120: o120.ply
  out121: o121.ply
  out122: o122.ply
  out123: o123.ply
  out124: o124.ply
  out125: o125.ply
  out126: o126.ply
  out127: o127.ply
  out128: o128.ply
  out129: o129.ply
  out130: o130.ply
  out131: o131.ply
  out132: o132.ply
  out133: o133.ply
  out134: o134.ply
  out135: o135.ply
  out136: o136.ply
  out137: o137.ply
  out138: o138.ply
  out139: o139.ply
  out140: o140.ply
  out141: o141.ply
  out142: o142.ply
  out143: o143.ply
  out144: o144.ply
  out145: o145.ply
  out146: o146.ply
  out147: o147.ply
  out148: o148.ply
  out149: o149.ply
  out150: o150.ply
  out151: o151.ply
  out152: o152.ply
  out153: o153.ply
  out154: o154.ply
  out155: o155.ply
  out156: o156.ply
  out157: o157.ply
  out158: o158.ply
  out159: o159.ply
  out160: o160.ply
  out161: o161.ply
  out162: o162.ply
  out163: o163.ply
  out164: o164.ply
  out165: o165.ply
  out166: o166.ply
  out167: o167.ply
  out168: o168.ply
  out169: o169.ply
  out170: o170.ply
  out171: o171.ply
  out172: o172.ply
  out173: o173.ply
  out174: o174.ply
  out175: o175.ply
  out176: o176.ply
  out177: o177.ply
  out178: o178.ply
  out179: o179.ply
  out180: o180.ply
  out181: o181.ply
  out182: o182.ply
  out183: o183.ply
  out184: o184.ply
  out185: o185.ply
  out186: o186.ply
  out187: o187.ply
  out188: o188.ply
  out189: o189.ply
  out190: o190.ply
  out191: o191.ply
  out192: o192.ply
  out193: o193.ply
  out194: o194.ply
  out195: o195.ply
  out196: o196.ply
  out197: o197.ply
  out198: o198.ply
  out199: o199.ply
  out200: o200.ply
  out201: o201.ply
  out202: o202.ply
  out203: o203.ply
  out204: o204.ply
  out205: o205.ply
  out206: o206.ply
  out207: o207.ply
  out208: o208.ply
  out209: o209.ply
  out210: o210.ply
  out211: o211.ply
  out212: o212.ply
  out213: o213.ply
  out214: o214.ply
  out215: o215.ply
  out216: o216.ply
  out217: o217.ply
  out218: o218.ply
  out219: o219.ply
  out220: o220.ply
  out221: o221.ply
  out222: o222.ply
  out223: o223.ply
  out224: o224.ply
  out225: o225.ply
  out226: o226.ply
  out227: o227.ply
  out228: o228.ply
  out229: o229.ply
  out230: o230.ply
  out231: o231.ply
  out232: o232.ply
  out233: o233.ply
  out234: o234.ply
  out235: o235.ply
  out236: o236.ply
  out237: o237.ply
  out238: o238.ply
  out239: o239.ply
  out240: o240.ply
  out241: o241.ply
  out242: o242.ply
  out243: o243.ply
  out244: o244.ply
  out245: o245.ply
  out246: o246.ply
  out247: o247.ply
  out248: o248.ply
  out249: o249.ply
  out250: o250.ply
  out251: o251.ply
  out252: o252.ply
  out253: o253.ply
  out254: o254.ply
  out255: o255.ply
  out256: o256.ply
  out257: o257.ply
  out258: o258.ply
  out259: o259.ply
  out260: o260.ply
  out261: o261.ply
  out262: o262.ply
  out263: o263.ply
  out264: o264.ply
  out265: o265.ply
  out266: o266.ply
  out267: o267.ply
  out268: o268.ply
  out269: o269.ply
  out270: o270.ply
  out271: o271.ply
  out272: o272.ply
  out273: o273.ply
  out274: o274.ply
  out275: o275.ply
  out276: o276.ply
  out277: o277.ply
  out278: o278.ply
  out279: o279.ply
  out280: o280.ply
  out281: o281.ply
  out282: o282.ply
  out283: o283.ply
  out284: o284.ply
  out285: o285.ply
  out286: o286.ply
  out287: o287.ply
  out288: o288.ply
  out289: o289.ply
  out290: o290.ply
  out291: o291.ply
  out292: o292.ply
  out293: o293.ply
  out294: o294.ply
  out295: o295.ply
  out296: o296.ply
  out297: o297.ply
  out298: o298.ply
  out299: o299.ply
stages:
  - id: stage.kind0
    label: s0000
    if: in000
    unless: in000
    options: {path: "${input.in000}", out: "${output.out000}", n: 0, x: 0.000, flag: false}
  - id: stage.kind1
    label: s0001
    options: {path: "${input.in001}", out: "${output.out001}", n: 1, x: 0.500, flag: true}
  - id: stage.kind2
    label: s0002
    options: {path: "${input.in002}", out: "${output.out002}", n: 2, x: 1.000, flag: false}
  - id: stage.kind3
    label: s0003
    options: {path: "${input.in003}", out: "${output.out003}", n: 3, x: 1.500, flag: true}
  - id: stage.kind4
    label: s0004
    if: in004
    options: {path: "${input.in004}", out: "${output.out004}", n: 4, x: 2.000, flag: false}
  - id: stage.kind5
    label: s0005
    unless: in035
    options: {path: "${input.in005}", out: "${output.out005}", n: 5, x: 2.500, flag: true}
  - id: stage.kind6
    label: s0006
    options: {path: "${input.in006}", out: "${output.out006}", n: 6, x: 3.000, flag: false}
  - id: stage.kind7
    label: s0007
    options: {path: "${input.in007}", out: "${output.out007}", n: 7, x: 3.500, flag: true}
  - id: stage.kind8
    label: s0008
    if: in008
    options: {path: "${input.in008}", out: "${output.out008}", n: 8, x: 4.000, flag: false}
  - id: stage.kind9
    label: s0009
    options: {path: "${input.in009}", out: "${output.out009}", n: 9, x: 4.500, flag: true}
  - id: stage.kind10
    label: s0010
    unless: in070
    options: {path: "${input.in010}", out: "${output.out010}", n: 10, x: 5.000, flag: false}
  - id: stage.kind11
    label: s0011
    options: {path: "${input.in011}", out: "${output.out011}", n: 11, x: 5.500, flag: true}
  - id: stage.kind12
    label: s0012
    if: in012
    options: {path: "${input.in012}", out: "${output.out012}", n: 12, x: 6.000, flag: false}
  - id: stage.kind13
    label: s0013
    options: {path: "${input.in013}", out: "${output.out013}", n: 13, x: 6.500, flag: true}
  - id: stage.kind14
    label: s0014
    options: {path: "${input.in014}", out: "${output.out014}", n: 14, x: 7.000, flag: false}
  - id: stage.kind15
    label: s0015
    unless: in105
    options: {path: "${input.in015}", out: "${output.out015}", n: 15, x: 7.500, flag: true}
  - id: stage.kind16
    label: s0016
    if: in016
    options: {path: "${input.in016}", out: "${output.out016}", n: 16, x: 8.000, flag: false}
  - id: stage.kind0
    label: s0017
    options: {path: "${input.in017}", out: "${output.out017}", n: 17, x: 8.500, flag: true}
  - id: stage.kind1
    label: s0018
    options: {path: "${input.in018}", out: "${output.out018}", n: 18, x: 9.000, flag: false}
  - id: stage.kind2
    label: s0019
    options: {path: "${input.in019}", out: "${output.out019}", n: 19, x: 9.500, flag: true}
  - id: stage.kind3
    label: s0020
    if: in020
    unless: in140
    options: {path: "${input.in020}", out: "${output.out020}", n: 20, x: 10.000, flag: false}
  - id: stage.kind4
    label: s0021
    options: {path: "${input.in021}", out: "${output.out021}", n: 21, x: 10.500, flag: true}
  - id: stage.kind5
    label: s0022
    options: {path: "${input.in022}", out: "${output.out022}", n: 22, x: 11.000, flag: false}
  - id: stage.kind6
    label: s0023
    options: {path: "${input.in023}", out: "${output.out023}", n: 23, x: 11.500, flag: true}
  - id: stage.kind7
    label: s0024
    if: in024
    options: {path: "${input.in024}", out: "${output.out024}", n: 24, x: 12.000, flag: false}
  - id: stage.kind8
    label: s0025
    unless: in175
    options: {path: "${input.in025}", out: "${output.out025}", n: 25, x: 12.500, flag: true}
  - id: stage.kind9
    label: s0026
    options: {path: "${input.in026}", out: "${output.out026}", n: 26, x: 13.000, flag: false}
  - id: stage.kind10
    label: s0027
    options: {path: "${input.in027}", out: "${output.out027}", n: 27, x: 13.500, flag: true}
  - id: stage.kind11
    label: s0028
    if: in028
    options: {path: "${input.in028}", out: "${output.out028}", n: 28, x: 14.000, flag: false}
  - id: stage.kind12
    label: s0029
    options: {path: "${input.in029}", out: "${output.out029}", n: 29, x: 14.500, flag: true}
  - id: stage.kind13
    label: s0030
    unless: in210
    options: {path: "${input.in030}", out: "${output.out030}", n: 30, x: 15.000, flag: false}
  - id: stage.kind14
    label: s0031
    options: {path: "${input.in031}", out: "${output.out031}", n: 31, x: 15.500, flag: true}
  - id: stage.kind15
    label: s0032
    if: in032
    options: {path: "${input.in032}", out: "${output.out032}", n: 32, x: 16.000, flag: false}
  - id: stage.kind16
    label: s0033
    options: {path: "${input.in033}", out: "${output.out033}", n: 33, x: 16.500, flag: true}
  - id: stage.kind0
    label: s0034
    options: {path: "${input.in034}", out: "${output.out034}", n: 34, x: 17.000, flag: false}
  - id: stage.kind1
    label: s0035
    unless: in245
    options: {path: "${input.in035}", out: "${output.out035}", n: 35, x: 17.500, flag: true}
  - id: stage.kind2
    label: s0036
    if: in036
    options: {path: "${input.in036}", out: "${output.out036}", n: 36, x: 18.000, flag: false}
  - id: stage.kind3
    label: s0037
    options: {path: "${input.in037}", out: "${output.out037}", n: 37, x: 18.500, flag: true}
  - id: stage.kind4
    label: s0038
    options: {path: "${input.in038}", out: "${output.out038}", n: 38, x: 19.000, flag: false}
  - id: stage.kind5
    label: s0039
    options: {path: "${input.in039}", out: "${output.out039}", n: 39, x: 19.500, flag: true}
  - id: stage.kind6
    label: s0040
    if: in040
    unless: in280
    options: {path: "${input.in040}", out: "${output.out040}", n: 40, x: 20.000, flag: false}
  - id: stage.kind7
    label: s0041
    options: {path: "${input.in041}", out: "${output.out041}", n: 41, x: 20.500, flag: true}
  - id: stage.kind8
    label: s0042
    options: {path: "${input.in042}", out: "${output.out042}", n: 42, x: 21.000, flag: false}
  - id: stage.kind9
    label: s0043
    options: {path: "${input.in043}", out: "${output.out043}", n: 43, x: 21.500, flag: true}
  - id: stage.kind10
    label: s0044
    if: in044
    options: {path: "${input.in044}", out: "${output.out044}", n: 44, x: 22.000, flag: false}
  - id: stage.kind11
    label: s0045
    unless: in015
    options: {path: "${input.in045}", out: "${output.out045}", n: 45, x: 22.500, flag: true}
  - id: stage.kind12
    label: s0046
    options: {path: "${input.in046}", out: "${output.out046}", n: 46, x: 23.000, flag: false}
  - id: stage.kind13
    label: s0047
    options: {path: "${input.in047}", out: "${output.out047}", n: 47, x: 23.500, flag: true}
  - id: stage.kind14
    label: s0048
    if: in048
    options: {path: "${input.in048}", out: "${output.out048}", n: 48, x: 24.000, flag: false}
  - id: stage.kind15
    label: s0049
    options: {path: "${input.in049}", out: "${output.out049}", n: 49, x: 24.500, flag: true}
  - id: stage.kind16
    label: s0050
    unless: in050
    options: {path: "${input.in050}", out: "${output.out050}", n: 50, x: 25.000, flag: false}
  - id: stage.kind0
    label: s0051
    options: {path: "${input.in051}", out: "${output.out051}", n: 51, x: 25.500, flag: true}
  - id: stage.kind1
    label: s0052
    if: in052
    options: {path: "${input.in052}", out: "${output.out052}", n: 52, x: 26.000, flag: false}
  - id: stage.kind2
    label: s0053
    options: {path: "${input.in053}", out: "${output.out053}", n: 53, x: 26.500, flag: true}
  - id: stage.kind3
    label: s0054
    options: {path: "${input.in054}", out: "${output.out054}", n: 54, x: 27.000, flag: false}
  - id: stage.kind4
    label: s0055
    unless: in085
    options: {path: "${input.in055}", out: "${output.out055}", n: 55, x: 27.500, flag: true}
  - id: stage.kind5
    label: s0056
    if: in056
    options: {path: "${input.in056}", out: "${output.out056}", n: 56, x: 28.000, flag: false}
  - id: stage.kind6
    label: s0057
    options: {path: "${input.in057}", out: "${output.out057}", n: 57, x: 28.500, flag: true}
  - id: stage.kind7
    label: s0058
    options: {path: "${input.in058}", out: "${output.out058}", n: 58, x: 29.000, flag: false}
  - id: stage.kind8
    label: s0059
    options: {path: "${input.in059}", out: "${output.out059}", n: 59, x: 29.500, flag: true}
  - id: stage.kind9
    label: s0060
    if: in060
    unless: in120
    options: {path: "${input.in060}", out: "${output.out060}", n: 60, x: 30.000, flag: false}
  - id: stage.kind10
    label: s0061
    options: {path: "${input.in061}", out: "${output.out061}", n: 61, x: 30.500, flag: true}
  - id: stage.kind11
    label: s0062
    options: {path: "${input.in062}", out: "${output.out062}", n: 62, x: 31.000, flag: false}
  - id: stage.kind12
    label: s0063
    options: {path: "${input.in063}", out: "${output.out063}", n: 63, x: 31.500, flag: true}
  - id: stage.kind13
    label: s0064
    if: in064
    options: {path: "${input.in064}", out: "${output.out064}", n: 64, x: 32.000, flag: false}
  - id: stage.kind14
    label: s0065
    unless: in155
    options: {path: "${input.in065}", out: "${output.out065}", n: 65, x: 32.500, flag: true}
  - id: stage.kind15
    label: s0066
    options: {path: "${input.in066}", out: "${output.out066}", n: 66, x: 33.000, flag: false}
  - id: stage.kind16
    label: s0067
    options: {path: "${input.in067}", out: "${output.out067}", n: 67, x: 33.500, flag: true}
  - id: stage.kind0
    label: s0068
    if: in068
    options: {path: "${input.in068}", out: "${output.out068}", n: 68, x: 34.000, flag: false}
  - id: stage.kind1
    label: s0069
    options: {path: "${input.in069}", out: "${output.out069}", n: 69, x: 34.500, flag: true}
  - id: stage.kind2
    label: s0070
    unless: in190
    options: {path: "${input.in070}", out: "${output.out070}", n: 70, x: 35.000, flag: false}
  - id: stage.kind3
    label: s0071
    options: {path: "${input.in071}", out: "${output.out071}", n: 71, x: 35.500, flag: true}
  - id: stage.kind4
    label: s0072
    if: in072
    options: {path: "${input.in072}", out: "${output.out072}", n: 72, x: 36.000, flag: false}
  - id: stage.kind5
    label: s0073
    options: {path: "${input.in073}", out: "${output.out073}", n: 73, x: 36.500, flag: true}
  - id: stage.kind6
    label: s0074
    options: {path: "${input.in074}", out: "${output.out074}", n: 74, x: 37.000, flag: false}
  - id: stage.kind7
    label: s0075
    unless: in225
    options: {path: "${input.in075}", out: "${output.out075}", n: 75, x: 37.500, flag: true}
  - id: stage.kind8
    label: s0076
    if: in076
    options: {path: "${input.in076}", out: "${output.out076}", n: 76, x: 38.000, flag: false}
  - id: stage.kind9
    label: s0077
    options: {path: "${input.in077}", out: "${output.out077}", n: 77, x: 38.500, flag: true}
  - id: stage.kind10
    label: s0078
    options: {path: "${input.in078}", out: "${output.out078}", n: 78, x: 39.000, flag: false}
  - id: stage.kind11
    label: s0079
    options: {path: "${input.in079}", out: "${output.out079}", n: 79, x: 39.500, flag: true}
  - id: stage.kind12
    label: s0080
    if: in080
    unless: in260
    options: {path: "${input.in080}", out: "${output.out080}", n: 80, x: 40.000, flag: false}
  - id: stage.kind13
    label: s0081
    options: {path: "${input.in081}", out: "${output.out081}", n: 81, x: 40.500, flag: true}
  - id: stage.kind14
    label: s0082
    options: {path: "${input.in082}", out: "${output.out082}", n: 82, x: 41.000, flag: false}
  - id: stage.kind15
    label: s0083
    options: {path: "${input.in083}", out: "${output.out083}", n: 83, x: 41.500, flag: true}
  - id: stage.kind16
    label: s0084
    if: in084
    options: {path: "${input.in084}", out: "${output.out084}", n: 84, x: 42.000, flag: false}
  - id: stage.kind0
    label: s0085
    unless: in295
    options: {path: "${input.in085}", out: "${output.out085}", n: 85, x: 42.500, flag: true}
  - id: stage.kind1
    label: s0086
    options: {path: "${input.in086}", out: "${output.out086}", n: 86, x: 43.000, flag: false}
  - id: stage.kind2
    label: s0087
    options: {path: "${input.in087}", out: "${output.out087}", n: 87, x: 43.500, flag: true}
  - id: stage.kind3
    label: s0088
    if: in088
    options: {path: "${input.in088}", out: "${output.out088}", n: 88, x: 44.000, flag: false}
  - id: stage.kind4
    label: s0089
    options: {path: "${input.in089}", out: "${output.out089}", n: 89, x: 44.500, flag: true}
  - id: stage.kind5
    label: s0090
    unless: in030
    options: {path: "${input.in090}", out: "${output.out090}", n: 90, x: 45.000, flag: false}
  - id: stage.kind6
    label: s0091
    options: {path: "${input.in091}", out: "${output.out091}", n: 91, x: 45.500, flag: true}
  - id: stage.kind7
    label: s0092
    if: in092
    options: {path: "${input.in092}", out: "${output.out092}", n: 92, x: 46.000, flag: false}
  - id: stage.kind8
    label: s0093
    options: {path: "${input.in093}", out: "${output.out093}", n: 93, x: 46.500, flag: true}
  - id: stage.kind9
    label: s0094
    options: {path: "${input.in094}", out: "${output.out094}", n: 94, x: 47.000, flag: false}
  - id: stage.kind10
    label: s0095
    unless: in065
    options: {path: "${input.in095}", out: "${output.out095}", n: 95, x: 47.500, flag: true}
  - id: stage.kind11
    label: s0096
    if: in096
    options: {path: "${input.in096}", out: "${output.out096}", n: 96, x: 48.000, flag: false}
  - id: stage.kind12
    label: s0097
    options: {path: "${input.in097}", out: "${output.out097}", n: 97, x: 48.500, flag: true}
  - id: stage.kind13
    label: s0098
    options: {path: "${input.in098}", out: "${output.out098}", n: 98, x: 49.000, flag: false}
  - id: stage.kind14
    label: s0099
    options: {path: "${input.in099}", out: "${output.out099}", n: 99, x: 49.500, flag: true}
  - id: stage.kind15
    label: s0100
    if: in100
    unless: in100
    options: {path: "${input.in100}", out: "${output.out100}", n: 100, x: 50.000, flag: false}
  - id: stage.kind16
    label: s0101
    options: {path: "${input.in101}", out: "${output.out101}", n: 101, x: 50.500, flag: true}
  - id: stage.kind0
    label: s0102
    options: {path: "${input.in102}", out: "${output.out102}", n: 102, x: 51.000, flag: false}
  - id: stage.kind1
    label: s0103
    options: {path: "${input.in103}", out: "${output.out103}", n: 103, x: 51.500, flag: true}
  - id: stage.kind2
    label: s0104
    if: in104
    options: {path: "${input.in104}", out: "${output.out104}", n: 104, x: 52.000, flag: false}
  - id: stage.kind3
    label: s0105
    unless: in135
    options: {path: "${input.in105}", out: "${output.out105}", n: 105, x: 52.500, flag: true}
  - id: stage.kind4
    label: s0106
    options: {path: "${input.in106}", out: "${output.out106}", n: 106, x: 53.000, flag: false}
  - id: stage.kind5
    label: s0107
    options: {path: "${input.in107}", out: "${output.out107}", n: 107, x: 53.500, flag: true}
  - id: stage.kind6
    label: s0108
    if: in108
    options: {path: "${input.in108}", out: "${output.out108}", n: 108, x: 54.000, flag: false}
  - id: stage.kind7
    label: s0109
    options: {path: "${input.in109}", out: "${output.out109}", n: 109, x: 54.500, flag: true}
  - id: stage.kind8
    label: s0110
    unless: in170
    options: {path: "${input.in110}", out: "${output.out110}", n: 110, x: 55.000, flag: false}
  - id: stage.kind9
    label: s0111
    options: {path: "${input.in111}", out: "${output.out111}", n: 111, x: 55.500, flag: true}
  - id: stage.kind10
    label: s0112
    if: in112
    options: {path: "${input.in112}", out: "${output.out112}", n: 112, x: 56.000, flag: false}
  - id: stage.kind11
    label: s0113
    options: {path: "${input.in113}", out: "${output.out113}", n: 113, x: 56.500, flag: true}
  - id: stage.kind12
    label: s0114
    options: {path: "${input.in114}", out: "${output.out114}", n: 114, x: 57.000, flag: false}
  - id: stage.kind13
    label: s0115
    unless: in205
    options: {path: "${input.in115}", out: "${output.out115}", n: 115, x: 57.500, flag: true}
  - id: stage.kind14
    label: s0116
    if: in116
    options: {path: "${input.in116}", out: "${output.out116}", n: 116, x: 58.000, flag: false}
  - id: stage.kind15
    label: s0117
    options: {path: "${input.in117}", out: "${output.out117}", n: 117, x: 58.500, flag: true}
  - id: stage.kind16
    label: s0118
    options: {path: "${input.in118}", out: "${output.out118}", n: 118, x: 59.000, flag: false}
  - id: stage.kind0
    label: s0119
    options: {path: "${input.in119}", out: "${output.out119}", n: 119, x: 59.500, flag: true}
  - id: stage.kind1
    label: s0120
    if: in120
    unless: in240
    options: {path: "${input.in120}", out: "${output.out120}", n: 120, x: 60.000, flag: false}
  - id: stage.kind2
    label: s0121
    options: {path: "${input.in121}", out: "${output.out121}", n: 121, x: 60.500, flag: true}
  - id: stage.kind3
    label: s0122
    options: {path: "${input.in122}", out: "${output.out122}", n: 122, x: 61.000, flag: false}
  - id: stage.kind4
    label: s0123
    options: {path: "${input.in123}", out: "${output.out123}", n: 123, x: 61.500, flag: true}
  - id: stage.kind5
    label: s0124
    if: in124
    options: {path: "${input.in124}", out: "${output.out124}", n: 124, x: 62.000, flag: false}
  - id: stage.kind6
    label: s0125
    unless: in275
    options: {path: "${input.in125}", out: "${output.out125}", n: 125, x: 62.500, flag: true}
  - id: stage.kind7
    label: s0126
    options: {path: "${input.in126}", out: "${output.out126}", n: 126, x: 63.000, flag: false}
  - id: stage.kind8
    label: s0127
    options: {path: "${input.in127}", out: "${output.out127}", n: 127, x: 63.500, flag: true}
  - id: stage.kind9
    label: s0128
    if: in128
    options: {path: "${input.in128}", out: "${output.out128}", n: 128, x: 64.000, flag: false}
  - id: stage.kind10
    label: s0129
    options: {path: "${input.in129}", out: "${output.out129}", n: 129, x: 64.500, flag: true}
  - id: stage.kind11
    label: s0130
    unless: in010
    options: {path: "${input.in130}", out: "${output.out130}", n: 130, x: 65.000, flag: false}
  - id: stage.kind12
    label: s0131
    options: {path: "${input.in131}", out: "${output.out131}", n: 131, x: 65.500, flag: true}
  - id: stage.kind13
    label: s0132
    if: in132
    options: {path: "${input.in132}", out: "${output.out132}", n: 132, x: 66.000, flag: false}
  - id: stage.kind14
    label: s0133
    options: {path: "${input.in133}", out: "${output.out133}", n: 133, x: 66.500, flag: true}
  - id: stage.kind15
    label: s0134
    options: {path: "${input.in134}", out: "${output.out134}", n: 134, x: 67.000, flag: false}
  - id: stage.kind16
    label: s0135
    unless: in045
    options: {path: "${input.in135}", out: "${output.out135}", n: 135, x: 67.500, flag: true}
  - id: stage.kind0
    label: s0136
    if: in136
    options: {path: "${input.in136}", out: "${output.out136}", n: 136, x: 68.000, flag: false}
  - id: stage.kind1
    label: s0137
    options: {path: "${input.in137}", out: "${output.out137}", n: 137, x: 68.500, flag: true}
  - id: stage.kind2
    label: s0138
    options: {path: "${input.in138}", out: "${output.out138}", n: 138, x: 69.000, flag: false}
  - id: stage.kind3
    label: s0139
    options: {path: "${input.in139}", out: "${output.out139}", n: 139, x: 69.500, flag: true}
  - id: stage.kind4
    label: s0140
    if: in140
    unless: in080
    options: {path: "${input.in140}", out: "${output.out140}", n: 140, x: 70.000, flag: false}
  - id: stage.kind5
    label: s0141
    options: {path: "${input.in141}", out: "${output.out141}", n: 141, x: 70.500, flag: true}
  - id: stage.kind6
    label: s0142
    options: {path: "${input.in142}", out: "${output.out142}", n: 142, x: 71.000, flag: false}
  - id: stage.kind7
    label: s0143
    options: {path: "${input.in143}", out: "${output.out143}", n: 143, x: 71.500, flag: true}
  - id: stage.kind8
    label: s0144
    if: in144
    options: {path: "${input.in144}", out: "${output.out144}", n: 144, x: 72.000, flag: false}
  - id: stage.kind9
    label: s0145
    unless: in115
    options: {path: "${input.in145}", out: "${output.out145}", n: 145, x: 72.500, flag: true}
  - id: stage.kind10
    label: s0146
    options: {path: "${input.in146}", out: "${output.out146}", n: 146, x: 73.000, flag: false}
  - id: stage.kind11
    label: s0147
    options: {path: "${input.in147}", out: "${output.out147}", n: 147, x: 73.500, flag: true}
  - id: stage.kind12
    label: s0148
    if: in148
    options: {path: "${input.in148}", out: "${output.out148}", n: 148, x: 74.000, flag: false}
  - id: stage.kind13
    label: s0149
    options: {path: "${input.in149}", out: "${output.out149}", n: 149, x: 74.500, flag: true}
  - id: stage.kind14
    label: s0150
    unless: in150
    options: {path: "${input.in150}", out: "${output.out150}", n: 150, x: 75.000, flag: false}
  - id: stage.kind15
    label: s0151
    options: {path: "${input.in151}", out: "${output.out151}", n: 151, x: 75.500, flag: true}
  - id: stage.kind16
    label: s0152
    if: in152
    options: {path: "${input.in152}", out: "${output.out152}", n: 152, x: 76.000, flag: false}
  - id: stage.kind0
    label: s0153
    options: {path: "${input.in153}", out: "${output.out153}", n: 153, x: 76.500, flag: true}
  - id: stage.kind1
    label: s0154
    options: {path: "${input.in154}", out: "${output.out154}", n: 154, x: 77.000, flag: false}
  - id: stage.kind2
    label: s0155
    unless: in185
    options: {path: "${input.in155}", out: "${output.out155}", n: 155, x: 77.500, flag: true}
  - id: stage.kind3
    label: s0156
    if: in156
    options: {path: "${input.in156}", out: "${output.out156}", n: 156, x: 78.000, flag: false}
  - id: stage.kind4
    label: s0157
    options: {path: "${input.in157}", out: "${output.out157}", n: 157, x: 78.500, flag: true}
  - id: stage.kind5
    label: s0158
    options: {path: "${input.in158}", out: "${output.out158}", n: 158, x: 79.000, flag: false}
  - id: stage.kind6
    label: s0159
    options: {path: "${input.in159}", out: "${output.out159}", n: 159, x: 79.500, flag: true}
  - id: stage.kind7
    label: s0160
    if: in160
    unless: in220
    options: {path: "${input.in160}", out: "${output.out160}", n: 160, x: 80.000, flag: false}
  - id: stage.kind8
    label: s0161
    options: {path: "${input.in161}", out: "${output.out161}", n: 161, x: 80.500, flag: true}
  - id: stage.kind9
    label: s0162
    options: {path: "${input.in162}", out: "${output.out162}", n: 162, x: 81.000, flag: false}
  - id: stage.kind10
    label: s0163
    options: {path: "${input.in163}", out: "${output.out163}", n: 163, x: 81.500, flag: true}
  - id: stage.kind11
    label: s0164
    if: in164
    options: {path: "${input.in164}", out: "${output.out164}", n: 164, x: 82.000, flag: false}
  - id: stage.kind12
    label: s0165
    unless: in255
    options: {path: "${input.in165}", out: "${output.out165}", n: 165, x: 82.500, flag: true}
  - id: stage.kind13
    label: s0166
    options: {path: "${input.in166}", out: "${output.out166}", n: 166, x: 83.000, flag: false}
  - id: stage.kind14
    label: s0167
    options: {path: "${input.in167}", out: "${output.out167}", n: 167, x: 83.500, flag: true}
  - id: stage.kind15
    label: s0168
    if: in168
    options: {path: "${input.in168}", out: "${output.out168}", n: 168, x: 84.000, flag: false}
  - id: stage.kind16
    label: s0169
    options: {path: "${input.in169}", out: "${output.out169}", n: 169, x: 84.500, flag: true}
  - id: stage.kind0
    label: s0170
    unless: in290
    options: {path: "${input.in170}", out: "${output.out170}", n: 170, x: 85.000, flag: false}
  - id: stage.kind1
    label: s0171
    options: {path: "${input.in171}", out: "${output.out171}", n: 171, x: 85.500, flag: true}
  - id: stage.kind2
    label: s0172
    if: in172
    options: {path: "${input.in172}", out: "${output.out172}", n: 172, x: 86.000, flag: false}
  - id: stage.kind3
    label: s0173
    options: {path: "${input.in173}", out: "${output.out173}", n: 173, x: 86.500, flag: true}
  - id: stage.kind4
    label: s0174
    options: {path: "${input.in174}", out: "${output.out174}", n: 174, x: 87.000, flag: false}
  - id: stage.kind5
    label: s0175
    unless: in025
    options: {path: "${input.in175}", out: "${output.out175}", n: 175, x: 87.500, flag: true}
  - id: stage.kind6
    label: s0176
    if: in176
    options: {path: "${input.in176}", out: "${output.out176}", n: 176, x: 88.000, flag: false}
  - id: stage.kind7
    label: s0177
    options: {path: "${input.in177}", out: "${output.out177}", n: 177, x: 88.500, flag: true}
  - id: stage.kind8
    label: s0178
    options: {path: "${input.in178}", out: "${output.out178}", n: 178, x: 89.000, flag: false}
  - id: stage.kind9
    label: s0179
    options: {path: "${input.in179}", out: "${output.out179}", n: 179, x: 89.500, flag: true}
  - id: stage.kind10
    label: s0180
    if: in180
    unless: in060
    options: {path: "${input.in180}", out: "${output.out180}", n: 180, x: 90.000, flag: false}
  - id: stage.kind11
    label: s0181
    options: {path: "${input.in181}", out: "${output.out181}", n: 181, x: 90.500, flag: true}
  - id: stage.kind12
    label: s0182
    options: {path: "${input.in182}", out: "${output.out182}", n: 182, x: 91.000, flag: false}
  - id: stage.kind13
    label: s0183
    options: {path: "${input.in183}", out: "${output.out183}", n: 183, x: 91.500, flag: true}
  - id: stage.kind14
    label: s0184
    if: in184
    options: {path: "${input.in184}", out: "${output.out184}", n: 184, x: 92.000, flag: false}
  - id: stage.kind15
    label: s0185
    unless: in095
    options: {path: "${input.in185}", out: "${output.out185}", n: 185, x: 92.500, flag: true}
  - id: stage.kind16
    label: s0186
    options: {path: "${input.in186}", out: "${output.out186}", n: 186, x: 93.000, flag: false}
  - id: stage.kind0
    label: s0187
    options: {path: "${input.in187}", out: "${output.out187}", n: 187, x: 93.500, flag: true}
  - id: stage.kind1
    label: s0188
    if: in188
    options: {path: "${input.in188}", out: "${output.out188}", n: 188, x: 94.000, flag: false}
  - id: stage.kind2
    label: s0189
    options: {path: "${input.in189}", out: "${output.out189}", n: 189, x: 94.500, flag: true}
  - id: stage.kind3
    label: s0190
    unless: in130
    options: {path: "${input.in190}", out: "${output.out190}", n: 190, x: 95.000, flag: false}
  - id: stage.kind4
    label: s0191
    options: {path: "${input.in191}", out: "${output.out191}", n: 191, x: 95.500, flag: true}
  - id: stage.kind5
    label: s0192
    if: in192
    options: {path: "${input.in192}", out: "${output.out192}", n: 192, x: 96.000, flag: false}
  - id: stage.kind6
    label: s0193
    options: {path: "${input.in193}", out: "${output.out193}", n: 193, x: 96.500, flag: true}
  - id: stage.kind7
    label: s0194
    options: {path: "${input.in194}", out: "${output.out194}", n: 194, x: 97.000, flag: false}
  - id: stage.kind8
    label: s0195
    unless: in165
    options: {path: "${input.in195}", out: "${output.out195}", n: 195, x: 97.500, flag: true}
  - id: stage.kind9
    label: s0196
    if: in196
    options: {path: "${input.in196}", out: "${output.out196}", n: 196, x: 98.000, flag: false}
  - id: stage.kind10
    label: s0197
    options: {path: "${input.in197}", out: "${output.out197}", n: 197, x: 98.500, flag: true}
  - id: stage.kind11
    label: s0198
    options: {path: "${input.in198}", out: "${output.out198}", n: 198, x: 99.000, flag: false}
  - id: stage.kind12
    label: s0199
    options: {path: "${input.in199}", out: "${output.out199}", n: 199, x: 99.500, flag: true}
  - id: stage.kind13
    label: s0200
    if: in200
    unless: in200
    options: {path: "${input.in200}", out: "${output.out200}", n: 200, x: 100.000, flag: false}
  - id: stage.kind14
    label: s0201
    options: {path: "${input.in201}", out: "${output.out201}", n: 201, x: 100.500, flag: true}
  - id: stage.kind15
    label: s0202
    options: {path: "${input.in202}", out: "${output.out202}", n: 202, x: 101.000, flag: false}
  - id: stage.kind16
    label: s0203
    options: {path: "${input.in203}", out: "${output.out203}", n: 203, x: 101.500, flag: true}
  - id: stage.kind0
    label: s0204
    if: in204
    options: {path: "${input.in204}", out: "${output.out204}", n: 204, x: 102.000, flag: false}
  - id: stage.kind1
    label: s0205
    unless: in235
    options: {path: "${input.in205}", out: "${output.out205}", n: 205, x: 102.500, flag: true}
  - id: stage.kind2
    label: s0206
    options: {path: "${input.in206}", out: "${output.out206}", n: 206, x: 103.000, flag: false}
  - id: stage.kind3
    label: s0207
    options: {path: "${input.in207}", out: "${output.out207}", n: 207, x: 103.500, flag: true}
  - id: stage.kind4
    label: s0208
    if: in208
    options: {path: "${input.in208}", out: "${output.out208}", n: 208, x: 104.000, flag: false}
  - id: stage.kind5
    label: s0209
    options: {path: "${input.in209}", out: "${output.out209}", n: 209, x: 104.500, flag: true}
  - id: stage.kind6
    label: s0210
    unless: in270
    options: {path: "${input.in210}", out: "${output.out210}", n: 210, x: 105.000, flag: false}
  - id: stage.kind7
    label: s0211
    options: {path: "${input.in211}", out: "${output.out211}", n: 211, x: 105.500, flag: true}
  - id: stage.kind8
    label: s0212
    if: in212
    options: {path: "${input.in212}", out: "${output.out212}", n: 212, x: 106.000, flag: false}
  - id: stage.kind9
    label: s0213
    options: {path: "${input.in213}", out: "${output.out213}", n: 213, x: 106.500, flag: true}
  - id: stage.kind10
    label: s0214
    options: {path: "${input.in214}", out: "${output.out214}", n: 214, x: 107.000, flag: false}
  - id: stage.kind11
    label: s0215
    unless: in005
    options: {path: "${input.in215}", out: "${output.out215}", n: 215, x: 107.500, flag: true}
  - id: stage.kind12
    label: s0216
    if: in216
    options: {path: "${input.in216}", out: "${output.out216}", n: 216, x: 108.000, flag: false}
  - id: stage.kind13
    label: s0217
    options: {path: "${input.in217}", out: "${output.out217}", n: 217, x: 108.500, flag: true}
  - id: stage.kind14
    label: s0218
    options: {path: "${input.in218}", out: "${output.out218}", n: 218, x: 109.000, flag: false}
  - id: stage.kind15
    label: s0219
    options: {path: "${input.in219}", out: "${output.out219}", n: 219, x: 109.500, flag: true}
  - id: stage.kind16
    label: s0220
    if: in220
    unless: in040
    options: {path: "${input.in220}", out: "${output.out220}", n: 220, x: 110.000, flag: false}
  - id: stage.kind0
    label: s0221
    options: {path: "${input.in221}", out: "${output.out221}", n: 221, x: 110.500, flag: true}
  - id: stage.kind1
    label: s0222
    options: {path: "${input.in222}", out: "${output.out222}", n: 222, x: 111.000, flag: false}
  - id: stage.kind2
    label: s0223
    options: {path: "${input.in223}", out: "${output.out223}", n: 223, x: 111.500, flag: true}
  - id: stage.kind3
    label: s0224
    if: in224
    options: {path: "${input.in224}", out: "${output.out224}", n: 224, x: 112.000, flag: false}
  - id: stage.kind4
    label: s0225
    unless: in075
    options: {path: "${input.in225}", out: "${output.out225}", n: 225, x: 112.500, flag: true}
  - id: stage.kind5
    label: s0226
    options: {path: "${input.in226}", out: "${output.out226}", n: 226, x: 113.000, flag: false}
  - id: stage.kind6
    label: s0227
    options: {path: "${input.in227}", out: "${output.out227}", n: 227, x: 113.500, flag: true}
  - id: stage.kind7
    label: s0228
    if: in228
    options: {path: "${input.in228}", out: "${output.out228}", n: 228, x: 114.000, flag: false}
  - id: stage.kind8
    label: s0229
    options: {path: "${input.in229}", out: "${output.out229}", n: 229, x: 114.500, flag: true}
  - id: stage.kind9
    label: s0230
    unless: in110
    options: {path: "${input.in230}", out: "${output.out230}", n: 230, x: 115.000, flag: false}
  - id: stage.kind10
    label: s0231
    options: {path: "${input.in231}", out: "${output.out231}", n: 231, x: 115.500, flag: true}
  - id: stage.kind11
    label: s0232
    if: in232
    options: {path: "${input.in232}", out: "${output.out232}", n: 232, x: 116.000, flag: false}
  - id: stage.kind12
    label: s0233
    options: {path: "${input.in233}", out: "${output.out233}", n: 233, x: 116.500, flag: true}
  - id: stage.kind13
    label: s0234
    options: {path: "${input.in234}", out: "${output.out234}", n: 234, x: 117.000, flag: false}
  - id: stage.kind14
    label: s0235
    unless: in145
    options: {path: "${input.in235}", out: "${output.out235}", n: 235, x: 117.500, flag: true}
  - id: stage.kind15
    label: s0236
    if: in236
    options: {path: "${input.in236}", out: "${output.out236}", n: 236, x: 118.000, flag: false}
  - id: stage.kind16
    label: s0237
    options: {path: "${input.in237}", out: "${output.out237}", n: 237, x: 118.500, flag: true}
  - id: stage.kind0
    label: s0238
    options: {path: "${input.in238}", out: "${output.out238}", n: 238, x: 119.000, flag: false}
  - id: stage.kind1
    label: s0239
    options: {path: "${input.in239}", out: "${output.out239}", n: 239, x: 119.500, flag: true}
  - id: stage.kind2
    label: s0240
    if: in240
    unless: in180
    options: {path: "${input.in240}", out: "${output.out240}", n: 240, x: 120.000, flag: false}
  - id: stage.kind3
    label: s0241
    options: {path: "${input.in241}", out: "${output.out241}", n: 241, x: 120.500, flag: true}
  - id: stage.kind4
    label: s0242
    options: {path: "${input.in242}", out: "${output.out242}", n: 242, x: 121.000, flag: false}
  - id: stage.kind5
    label: s0243
    options: {path: "${input.in243}", out: "${output.out243}", n: 243, x: 121.500, flag: true}
  - id: stage.kind6
    label: s0244
    if: in244
    options: {path: "${input.in244}", out: "${output.out244}", n: 244, x: 122.000, flag: false}
  - id: stage.kind7
    label: s0245
    unless: in215
    options: {path: "${input.in245}", out: "${output.out245}", n: 245, x: 122.500, flag: true}
  - id: stage.kind8
    label: s0246
    options: {path: "${input.in246}", out: "${output.out246}", n: 246, x: 123.000, flag: false}
  - id: stage.kind9
    label: s0247
    options: {path: "${input.in247}", out: "${output.out247}", n: 247, x: 123.500, flag: true}
  - id: stage.kind10
    label: s0248
    if: in248
    options: {path: "${input.in248}", out: "${output.out248}", n: 248, x: 124.000, flag: false}
  - id: stage.kind11
    label: s0249
    options: {path: "${input.in249}", out: "${output.out249}", n: 249, x: 124.500, flag: true}
  - id: stage.kind12
    label: s0250
    unless: in250
    options: {path: "${input.in250}", out: "${output.out250}", n: 250, x: 125.000, flag: false}
  - id: stage.kind13
    label: s0251
    options: {path: "${input.in251}", out: "${output.out251}", n: 251, x: 125.500, flag: true}
  - id: stage.kind14
    label: s0252
    if: in252
    options: {path: "${input.in252}", out: "${output.out252}", n: 252, x: 126.000, flag: false}
  - id: stage.kind15
    label: s0253
    options: {path: "${input.in253}", out: "${output.out253}", n: 253, x: 126.500, flag: true}
  - id: stage.kind16
    label: s0254
    options: {path: "${input.in254}", out: "${output.out254}", n: 254, x: 127.000, flag: false}
  - id: stage.kind0
    label: s0255
    unless: in285
    options: {path: "${input.in255}", out: "${output.out255}", n: 255, x: 127.500, flag: true}
  - id: stage.kind1
    label: s0256
    if: in256
    options: {path: "${input.in256}", out: "${output.out256}", n: 256, x: 128.000, flag: false}
  - id: stage.kind2
    label: s0257
    options: {path: "${input.in257}", out: "${output.out257}", n: 257, x: 128.500, flag: true}
  - id: stage.kind3
    label: s0258
    options: {path: "${input.in258}", out: "${output.out258}", n: 258, x: 129.000, flag: false}
  - id: stage.kind4
    label: s0259
    options: {path: "${input.in259}", out: "${output.out259}", n: 259, x: 129.500, flag: true}
  - id: stage.kind5
    label: s0260
    if: in260
    unless: in020
    options: {path: "${input.in260}", out: "${output.out260}", n: 260, x: 130.000, flag: false}
  - id: stage.kind6
    label: s0261
    options: {path: "${input.in261}", out: "${output.out261}", n: 261, x: 130.500, flag: true}
  - id: stage.kind7
    label: s0262
    options: {path: "${input.in262}", out: "${output.out262}", n: 262, x: 131.000, flag: false}
  - id: stage.kind8
    label: s0263
    options: {path: "${input.in263}", out: "${output.out263}", n: 263, x: 131.500, flag: true}
  - id: stage.kind9
    label: s0264
    if: in264
    options: {path: "${input.in264}", out: "${output.out264}", n: 264, x: 132.000, flag: false}
  - id: stage.kind10
    label: s0265
    unless: in055
    options: {path: "${input.in265}", out: "${output.out265}", n: 265, x: 132.500, flag: true}
  - id: stage.kind11
    label: s0266
    options: {path: "${input.in266}", out: "${output.out266}", n: 266, x: 133.000, flag: false}
  - id: stage.kind12
    label: s0267
    options: {path: "${input.in267}", out: "${output.out267}", n: 267, x: 133.500, flag: true}
  - id: stage.kind13
    label: s0268
    if: in268
    options: {path: "${input.in268}", out: "${output.out268}", n: 268, x: 134.000, flag: false}
  - id: stage.kind14
    label: s0269
    options: {path: "${input.in269}", out: "${output.out269}", n: 269, x: 134.500, flag: true}
  - id: stage.kind15
    label: s0270
    unless: in090
    options: {path: "${input.in270}", out: "${output.out270}", n: 270, x: 135.000, flag: false}
  - id: stage.kind16
    label: s0271
    options: {path: "${input.in271}", out: "${output.out271}", n: 271, x: 135.500, flag: true}
  - id: stage.kind0
    label: s0272
    if: in272
    options: {path: "${input.in272}", out: "${output.out272}", n: 272, x: 136.000, flag: false}
  - id: stage.kind1
    label: s0273
    options: {path: "${input.in273}", out: "${output.out273}", n: 273, x: 136.500, flag: true}
  - id: stage.kind2
    label: s0274
    options: {path: "${input.in274}", out: "${output.out274}", n: 274, x: 137.000, flag: false}
  - id: stage.kind3
    label: s0275
    unless: in125
    options: {path: "${input.in275}", out: "${output.out275}", n: 275, x: 137.500, flag: true}
  - id: stage.kind4
    label: s0276
    if: in276
    options: {path: "${input.in276}", out: "${output.out276}", n: 276, x: 138.000, flag: false}
  - id: stage.kind5
    label: s0277
    options: {path: "${input.in277}", out: "${output.out277}", n: 277, x: 138.500, flag: true}
  - id: stage.kind6
    label: s0278
    options: {path: "${input.in278}", out: "${output.out278}", n: 278, x: 139.000, flag: false}
  - id: stage.kind7
    label: s0279
    options: {path: "${input.in279}", out: "${output.out279}", n: 279, x: 139.500, flag: true}
  - id: stage.kind8
    label: s0280
    if: in280
    unless: in160
    options: {path: "${input.in280}", out: "${output.out280}", n: 280, x: 140.000, flag: false}
  - id: stage.kind9
    label: s0281
    options: {path: "${input.in281}", out: "${output.out281}", n: 281, x: 140.500, flag: true}
  - id: stage.kind10
    label: s0282
    options: {path: "${input.in282}", out: "${output.out282}", n: 282, x: 141.000, flag: false}
  - id: stage.kind11
    label: s0283
    options: {path: "${input.in283}", out: "${output.out283}", n: 283, x: 141.500, flag: true}
  - id: stage.kind12
    label: s0284
    if: in284
    options: {path: "${input.in284}", out: "${output.out284}", n: 284, x: 142.000, flag: false}
  - id: stage.kind13
    label: s0285
    unless: in195
    options: {path: "${input.in285}", out: "${output.out285}", n: 285, x: 142.500, flag: true}
  - id: stage.kind14
    label: s0286
    options: {path: "${input.in286}", out: "${output.out286}", n: 286, x: 143.000, flag: false}
  - id: stage.kind15
    label: s0287
    options: {path: "${input.in287}", out: "${output.out287}", n: 287, x: 143.500, flag: true}
  - id: stage.kind16
    label: s0288
    if: in288
    options: {path: "${input.in288}", out: "${output.out288}", n: 288, x: 144.000, flag: false}
  - id: stage.kind0
    label: s0289
    options: {path: "${input.in289}", out: "${output.out289}", n: 289, x: 144.500, flag: true}
  - id: stage.kind1
    label: s0290
    unless: in230
    options: {path: "${input.in290}", out: "${output.out290}", n: 290, x: 145.000, flag: false}
  - id: stage.kind2
    label: s0291
    options: {path: "${input.in291}", out: "${output.out291}", n: 291, x: 145.500, flag: true}
  - id: stage.kind3
    label: s0292
    if: in292
    options: {path: "${input.in292}", out: "${output.out292}", n: 292, x: 146.000, flag: false}
  - id: stage.kind4
    label: s0293
    options: {path: "${input.in293}", out: "${output.out293}", n: 293, x: 146.500, flag: true}
  - id: stage.kind5
    label: s0294
    options: {path: "${input.in294}", out: "${output.out294}", n: 294, x: 147.000, flag: false}
  - id: stage.kind6
    label: s0295
    unless: in265
    options: {path: "${input.in295}", out: "${output.out295}", n: 295, x: 147.500, flag: true}
  - id: stage.kind7
    label: s0296
    if: in296
    options: {path: "${input.in296}", out: "${output.out296}", n: 296, x: 148.000, flag: false}
  - id: stage.kind8
    label: s0297
    options: {path: "${input.in297}", out: "${output.out297}", n: 297, x: 148.500, flag: true}
  - id: stage.kind9
    label: s0298
    options: {path: "${input.in298}", out: "${output.out298}", n: 298, x: 149.000, flag: false}
  - id: stage.kind10
    label: s0299
    options: {path: "${input.in299}", out: "${output.out299}", n: 299, x: 149.500, flag: true}
  - id: stage.kind11
    label: s0300
    if: in000
    unless: in000
    options: {path: "${input.in000}", out: "${output.out000}", n: 300, x: 150.000, flag: false}
  - id: stage.kind12
    label: s0301
    options: {path: "${input.in001}", out: "${output.out001}", n: 301, x: 150.500, flag: true}
  - id: stage.kind13
    label: s0302
    options: {path: "${input.in002}", out: "${output.out002}", n: 302, x: 151.000, flag: false}
  - id: stage.kind14
    label: s0303
    options: {path: "${input.in003}", out: "${output.out003}", n: 303, x: 151.500, flag: true}
  - id: stage.kind15
    label: s0304
    if: in004
    options: {path: "${input.in004}", out: "${output.out004}", n: 304, x: 152.000, flag: false}
  - id: stage.kind16
    label: s0305
    unless: in035
    options: {path: "${input.in005}", out: "${output.out005}", n: 305, x: 152.500, flag: true}
  - id: stage.kind0
    label: s0306
    options: {path: "${input.in006}", out: "${output.out006}", n: 306, x: 153.000, flag: false}
  - id: stage.kind1
    label: s0307
    options: {path: "${input.in007}", out: "${output.out007}", n: 307, x: 153.500, flag: true}
  - id: stage.kind2
    label: s0308
    if: in008
    options: {path: "${input.in008}", out: "${output.out008}", n: 308, x: 154.000, flag: false}
  - id: stage.kind3
    label: s0309
    options: {path: "${input.in009}", out: "${output.out009}", n: 309, x: 154.500, flag: true}
  - id: stage.kind4
    label: s0310
    unless: in070
    options: {path: "${input.in010}", out: "${output.out010}", n: 310, x: 155.000, flag: false}
  - id: stage.kind5
    label: s0311
    options: {path: "${input.in011}", out: "${output.out011}", n: 311, x: 155.500, flag: true}
  - id: stage.kind6
    label: s0312
    if: in012
    options: {path: "${input.in012}", out: "${output.out012}", n: 312, x: 156.000, flag: false}
  - id: stage.kind7
    label: s0313
    options: {path: "${input.in013}", out: "${output.out013}", n: 313, x: 156.500, flag: true}
  - id: stage.kind8
    label: s0314
    options: {path: "${input.in014}", out: "${output.out014}", n: 314, x: 157.000, flag: false}
  - id: stage.kind9
    label: s0315
    unless: in105
    options: {path: "${input.in015}", out: "${output.out015}", n: 315, x: 157.500, flag: true}
  - id: stage.kind10
    label: s0316
    if: in016
    options: {path: "${input.in016}", out: "${output.out016}", n: 316, x: 158.000, flag: false}
  - id: stage.kind11
    label: s0317
    options: {path: "${input.in017}", out: "${output.out017}", n: 317, x: 158.500, flag: true}
  - id: stage.kind12
    label: s0318
    options: {path: "${input.in018}", out: "${output.out018}", n: 318, x: 159.000, flag: false}
  - id: stage.kind13
    label: s0319
    options: {path: "${input.in019}", out: "${output.out019}", n: 319, x: 159.500, flag: true}
  - id: stage.kind14
    label: s0320
    if: in020
    unless: in140
    options: {path: "${input.in020}", out: "${output.out020}", n: 320, x: 160.000, flag: false}
  - id: stage.kind15
    label: s0321
    options: {path: "${input.in021}", out: "${output.out021}", n: 321, x: 160.500, flag: true}
  - id: stage.kind16
    label: s0322
    options: {path: "${input.in022}", out: "${output.out022}", n: 322, x: 161.000, flag: false}
  - id: stage.kind0
    label: s0323
    options: {path: "${input.in023}", out: "${output.out023}", n: 323, x: 161.500, flag: true}
  - id: stage.kind1
    label: s0324
    if: in024
    options: {path: "${input.in024}", out: "${output.out024}", n: 324, x: 162.000, flag: false}
  - id: stage.kind2
    label: s0325
    unless: in175
    options: {path: "${input.in025}", out: "${output.out025}", n: 325, x: 162.500, flag: true}
  - id: stage.kind3
    label: s0326
    options: {path: "${input.in026}", out: "${output.out026}", n: 326, x: 163.000, flag: false}
  - id: stage.kind4
    label: s0327
    options: {path: "${input.in027}", out: "${output.out027}", n: 327, x: 163.500, flag: true}
  - id: stage.kind5
    label: s0328
    if: in028
    options: {path: "${input.in028}", out: "${output.out028}", n: 328, x: 164.000, flag: false}
  - id: stage.kind6
    label: s0329
    options: {path: "${input.in029}", out: "${output.out029}", n: 329, x: 164.500, flag: true}
  - id: stage.kind7
    label: s0330
    unless: in210
    options: {path: "${input.in030}", out: "${output.out030}", n: 330, x: 165.000, flag: false}
  - id: stage.kind8
    label: s0331
    options: {path: "${input.in031}", out: "${output.out031}", n: 331, x: 165.500, flag: true}
  - id: stage.kind9
    label: s0332
    if: in032
    options: {path: "${input.in032}", out: "${output.out032}", n: 332, x: 166.000, flag: false}
  - id: stage.kind10
    label: s0333
    options: {path: "${input.in033}", out: "${output.out033}", n: 333, x: 166.500, flag: true}
  - id: stage.kind11
    label: s0334
    options: {path: "${input.in034}", out: "${output.out034}", n: 334, x: 167.000, flag: false}
  - id: stage.kind12
    label: s0335
    unless: in245
    options: {path: "${input.in035}", out: "${output.out035}", n: 335, x: 167.500, flag: true}
  - id: stage.kind13
    label: s0336
    if: in036
    options: {path: "${input.in036}", out: "${output.out036}", n: 336, x: 168.000, flag: false}
  - id: stage.kind14
    label: s0337
    options: {path: "${input.in037}", out: "${output.out037}", n: 337, x: 168.500, flag: true}
  - id: stage.kind15
    label: s0338
    options: {path: "${input.in038}", out: "${output.out038}", n: 338, x: 169.000, flag: false}
  - id: stage.kind16
    label: s0339
    options: {path: "${input.in039}", out: "${output.out039}", n: 339, x: 169.500, flag: true}
  - id: stage.kind0
    label: s0340
    if: in040
    unless: in280
    options: {path: "${input.in040}", out: "${output.out040}", n: 340, x: 170.000, flag: false}
  - id: stage.kind1
    label: s0341
    options: {path: "${input.in041}", out: "${output.out041}", n: 341, x: 170.500, flag: true}
  - id: stage.kind2
    label: s0342
    options: {path: "${input.in042}", out: "${output.out042}", n: 342, x: 171.000, flag: false}
  - id: stage.kind3
    label: s0343
    options: {path: "${input.in043}", out: "${output.out043}", n: 343, x: 171.500, flag: true}
  - id: stage.kind4
    label: s0344
    if: in044
    options: {path: "${input.in044}", out: "${output.out044}", n: 344, x: 172.000, flag: false}
  - id: stage.kind5
    label: s0345
    unless: in015
    options: {path: "${input.in045}", out: "${output.out045}", n: 345, x: 172.500, flag: true}
  - id: stage.kind6
    label: s0346
    options: {path: "${input.in046}", out: "${output.out046}", n: 346, x: 173.000, flag: false}
  - id: stage.kind7
    label: s0347
    options: {path: "${input.in047}", out: "${output.out047}", n: 347, x: 173.500, flag: true}
  - id: stage.kind8
    label: s0348
    if: in048
    options: {path: "${input.in048}", out: "${output.out048}", n: 348, x: 174.000, flag: false}
  - id: stage.kind9
    label: s0349
    options: {path: "${input.in049}", out: "${output.out049}", n: 349, x: 174.500, flag: true}
  - id: stage.kind10
    label: s0350
    unless: in050
    options: {path: "${input.in050}", out: "${output.out050}", n: 350, x: 175.000, flag: false}
  - id: stage.kind11
    label: s0351
    options: {path: "${input.in051}", out: "${output.out051}", n: 351, x: 175.500, flag: true}
  - id: stage.kind12
    label: s0352
    if: in052
    options: {path: "${input.in052}", out: "${output.out052}", n: 352, x: 176.000, flag: false}
  - id: stage.kind13
    label: s0353
    options: {path: "${input.in053}", out: "${output.out053}", n: 353, x: 176.500, flag: true}
  - id: stage.kind14
    label: s0354
    options: {path: "${input.in054}", out: "${output.out054}", n: 354, x: 177.000, flag: false}
  - id: stage.kind15
    label: s0355
    unless: in085
    options: {path: "${input.in055}", out: "${output.out055}", n: 355, x: 177.500, flag: true}
  - id: stage.kind16
    label: s0356
    if: in056
    options: {path: "${input.in056}", out: "${output.out056}", n: 356, x: 178.000, flag: false}
  - id: stage.kind0
    label: s0357
    options: {path: "${input.in057}", out: "${output.out057}", n: 357, x: 178.500, flag: true}
  - id: stage.kind1
    label: s0358
    options: {path: "${input.in058}", out: "${output.out058}", n: 358, x: 179.000, flag: false}
  - id: stage.kind2
    label: s0359
    options: {path: "${input.in059}", out: "${output.out059}", n: 359, x: 179.500, flag: true}
  - id: stage.kind3
    label: s0360
    if: in060
    unless: in120
    options: {path: "${input.in060}", out: "${output.out060}", n: 360, x: 180.000, flag: false}
  - id: stage.kind4
    label: s0361
    options: {path: "${input.in061}", out: "${output.out061}", n: 361, x: 180.500, flag: true}
  - id: stage.kind5
    label: s0362
    options: {path: "${input.in062}", out: "${output.out062}", n: 362, x: 181.000, flag: false}
  - id: stage.kind6
    label: s0363
    options: {path: "${input.in063}", out: "${output.out063}", n: 363, x: 181.500, flag: true}
  - id: stage.kind7
    label: s0364
    if: in064
    options: {path: "${input.in064}", out: "${output.out064}", n: 364, x: 182.000, flag: false}
  - id: stage.kind8
    label: s0365
    unless: in155
    options: {path: "${input.in065}", out: "${output.out065}", n: 365, x: 182.500, flag: true}
  - id: stage.kind9
    label: s0366
    options: {path: "${input.in066}", out: "${output.out066}", n: 366, x: 183.000, flag: false}
  - id: stage.kind10
    label: s0367
    options: {path: "${input.in067}", out: "${output.out067}", n: 367, x: 183.500, flag: true}
  - id: stage.kind11
    label: s0368
    if: in068
    options: {path: "${input.in068}", out: "${output.out068}", n: 368, x: 184.000, flag: false}
  - id: stage.kind12
    label: s0369
    options: {path: "${input.in069}", out: "${output.out069}", n: 369, x: 184.500, flag: true}
  - id: stage.kind13
    label: s0370
    unless: in190
    options: {path: "${input.in070}", out: "${output.out070}", n: 370, x: 185.000, flag: false}
  - id: stage.kind14
    label: s0371
    options: {path: "${input.in071}", out: "${output.out071}", n: 371, x: 185.500, flag: true}
  - id: stage.kind15
    label: s0372
    if: in072
    options: {path: "${input.in072}", out: "${output.out072}", n: 372, x: 186.000, flag: false}
  - id: stage.kind16
    label: s0373
    options: {path: "${input.in073}", out: "${output.out073}", n: 373, x: 186.500, flag: true}
  - id: stage.kind0
    label: s0374
    options: {path: "${input.in074}", out: "${output.out074}", n: 374, x: 187.000, flag: false}
  - id: stage.kind1
    label: s0375
    unless: in225
    options: {path: "${input.in075}", out: "${output.out075}", n: 375, x: 187.500, flag: true}
  - id: stage.kind2
    label: s0376
    if: in076
    options: {path: "${input.in076}", out: "${output.out076}", n: 376, x: 188.000, flag: false}
  - id: stage.kind3
    label: s0377
    options: {path: "${input.in077}", out: "${output.out077}", n: 377, x: 188.500, flag: true}
  - id: stage.kind4
    label: s0378
    options: {path: "${input.in078}", out: "${output.out078}", n: 378, x: 189.000, flag: false}
  - id: stage.kind5
    label: s0379
    options: {path: "${input.in079}", out: "${output.out079}", n: 379, x: 189.500, flag: true}
  - id: stage.kind6
    label: s0380
    if: in080
    unless: in260
    options: {path: "${input.in080}", out: "${output.out080}", n: 380, x: 190.000, flag: false}
  - id: stage.kind7
    label: s0381
    options: {path: "${input.in081}", out: "${output.out081}", n: 381, x: 190.500, flag: true}
  - id: stage.kind8
    label: s0382
    options: {path: "${input.in082}", out: "${output.out082}", n: 382, x: 191.000, flag: false}
  - id: stage.kind9
    label: s0383
    options: {path: "${input.in083}", out: "${output.out083}", n: 383, x: 191.500, flag: true}
  - id: stage.kind10
    label: s0384
    if: in084
    options: {path: "${input.in084}", out: "${output.out084}", n: 384, x: 192.000, flag: false}
  - id: stage.kind11
    label: s0385
    unless: in295
    options: {path: "${input.in085}", out: "${output.out085}", n: 385, x: 192.500, flag: true}
  - id: stage.kind12
    label: s0386
    options: {path: "${input.in086}", out: "${output.out086}", n: 386, x: 193.000, flag: false}
  - id: stage.kind13
    label: s0387
    options: {path: "${input.in087}", out: "${output.out087}", n: 387, x: 193.500, flag: true}
  - id: stage.kind14
    label: s0388
    if: in088
    options: {path: "${input.in088}", out: "${output.out088}", n: 388, x: 194.000, flag: false}
  - id: stage.kind15
    label: s0389
    options: {path: "${input.in089}", out: "${output.out089}", n: 389, x: 194.500, flag: true}
  - id: stage.kind16
    label: s0390
    unless: in030
    options: {path: "${input.in090}", out: "${output.out090}", n: 390, x: 195.000, flag: false}
  - id: stage.kind0
    label: s0391
    options: {path: "${input.in091}", out: "${output.out091}", n: 391, x: 195.500, flag: true}
  - id: stage.kind1
    label: s0392
    if: in092
    options: {path: "${input.in092}", out: "${output.out092}", n: 392, x: 196.000, flag: false}
  - id: stage.kind2
    label: s0393
    options: {path: "${input.in093}", out: "${output.out093}", n: 393, x: 196.500, flag: true}
  - id: stage.kind3
    label: s0394
    options: {path: "${input.in094}", out: "${output.out094}", n: 394, x: 197.000, flag: false}
  - id: stage.kind4
    label: s0395
    unless: in065
    options: {path: "${input.in095}", out: "${output.out095}", n: 395, x: 197.500, flag: true}
  - id: stage.kind5
    label: s0396
    if: in096
    options: {path: "${input.in096}", out: "${output.out096}", n: 396, x: 198.000, flag: false}
  - id: stage.kind6
    label: s0397
    options: {path: "${input.in097}", out: "${output.out097}", n: 397, x: 198.500, flag: true}
  - id: stage.kind7
    label: s0398
    options: {path: "${input.in098}", out: "${output.out098}", n: 398, x: 199.000, flag: false}
  - id: stage.kind8
    label: s0399
    options: {path: "${input.in099}", out: "${output.out099}", n: 399, x: 199.500, flag: true}
  - id: stage.kind9
    label: s0400
    if: in100
    unless: in100
    options: {path: "${input.in100}", out: "${output.out100}", n: 400, x: 200.000, flag: false}
  - id: stage.kind10
    label: s0401
    options: {path: "${input.in101}", out: "${output.out101}", n: 401, x: 200.500, flag: true}
  - id: stage.kind11
    label: s0402
    options: {path: "${input.in102}", out: "${output.out102}", n: 402, x: 201.000, flag: false}
  - id: stage.kind12
    label: s0403
    options: {path: "${input.in103}", out: "${output.out103}", n: 403, x: 201.500, flag: true}
  - id: stage.kind13
    label: s0404
    if: in104
    options: {path: "${input.in104}", out: "${output.out104}", n: 404, x: 202.000, flag: false}
  - id: stage.kind14
    label: s0405
    unless: in135
    options: {path: "${input.in105}", out: "${output.out105}", n: 405, x: 202.500, flag: true}
  - id: stage.kind15
    label: s0406
    options: {path: "${input.in106}", out: "${output.out106}", n: 406, x: 203.000, flag: false}
  - id: stage.kind16
    label: s0407
    options: {path: "${input.in107}", out: "${output.out107}", n: 407, x: 203.500, flag: true}
  - id: stage.kind0
    label: s0408
    if: in108
    options: {path: "${input.in108}", out: "${output.out108}", n: 408, x: 204.000, flag: false}
  - id: stage.kind1
    label: s0409
    options: {path: "${input.in109}", out: "${output.out109}", n: 409, x: 204.500, flag: true}
  - id: stage.kind2
    label: s0410
    unless: in170
    options: {path: "${input.in110}", out: "${output.out110}", n: 410, x: 205.000, flag: false}
  - id: stage.kind3
    label: s0411
    options: {path: "${input.in111}", out: "${output.out111}", n: 411, x: 205.500, flag: true}
  - id: stage.kind4
    label: s0412
    if: in112
    options: {path: "${input.in112}", out: "${output.out112}", n: 412, x: 206.000, flag: false}
  - id: stage.kind5
    label: s0413
    options: {path: "${input.in113}", out: "${output.out113}", n: 413, x: 206.500, flag: true}
  - id: stage.kind6
    label: s0414
    options: {path: "${input.in114}", out: "${output.out114}", n: 414, x: 207.000, flag: false}
  - id: stage.kind7
    label: s0415
    unless: in205
    options: {path: "${input.in115}", out: "${output.out115}", n: 415, x: 207.500, flag: true}
  - id: stage.kind8
    label: s0416
    if: in116
    options: {path: "${input.in116}", out: "${output.out116}", n: 416, x: 208.000, flag: false}
  - id: stage.kind9
    label: s0417
    options: {path: "${input.in117}", out: "${output.out117}", n: 417, x: 208.500, flag: true}
  - id: stage.kind10
    label: s0418
    options: {path: "${input.in118}", out: "${output.out118}", n: 418, x: 209.000, flag: false}
  - id: stage.kind11
    label: s0419
    options: {path: "${input.in119}", out: "${output.out119}", n: 419, x: 209.500, flag: true}
  - id: stage.kind12
    label: s0420
    if: in120
    unless: in240
    options: {path: "${input.in120}", out: "${output.out120}", n: 420, x: 210.000, flag: false}
  - id: stage.kind13
    label: s0421
    options: {path: "${input.in121}", out: "${output.out121}", n: 421, x: 210.500, flag: true}
  - id: stage.kind14
    label: s0422
    options: {path: "${input.in122}", out: "${output.out122}", n: 422, x: 211.000, flag: false}
  - id: stage.kind15
    label: s0423
    options: {path: "${input.in123}", out: "${output.out123}", n: 423, x: 211.500, flag: true}
  - id: stage.kind16
    label: s0424
    if: in124
    options: {path: "${input.in124}", out: "${output.out124}", n: 424, x: 212.000, flag: false}
  - id: stage.kind0
    label: s0425
    unless: in275
    options: {path: "${input.in125}", out: "${output.out125}", n: 425, x: 212.500, flag: true}
  - id: stage.kind1
    label: s0426
    options: {path: "${input.in126}", out: "${output.out126}", n: 426, x: 213.000, flag: false}
  - id: stage.kind2
    label: s0427
    options: {path: "${input.in127}", out: "${output.out127}", n: 427, x: 213.500, flag: true}
  - id: stage.kind3
    label: s0428
    if: in128
    options: {path: "${input.in128}", out: "${output.out128}", n: 428, x: 214.000, flag: false}
  - id: stage.kind4
    label: s0429
    options: {path: "${input.in129}", out: "${output.out129}", n: 429, x: 214.500, flag: true}
  - id: stage.kind5
    label: s0430
    unless: in010
    options: {path: "${input.in130}", out: "${output.out130}", n: 430, x: 215.000, flag: false}
  - id: stage.kind6
    label: s0431
    options: {path: "${input.in131}", out: "${output.out131}", n: 431, x: 215.500, flag: true}
  - id: stage.kind7
    label: s0432
    if: in132
    options: {path: "${input.in132}", out: "${output.out132}", n: 432, x: 216.000, flag: false}
  - id: stage.kind8
    label: s0433
    options: {path: "${input.in133}", out: "${output.out133}", n: 433, x: 216.500, flag: true}
  - id: stage.kind9
    label: s0434
    options: {path: "${input.in134}", out: "${output.out134}", n: 434, x: 217.000, flag: false}
  - id: stage.kind10
    label: s0435
    unless: in045
    options: {path: "${input.in135}", out: "${output.out135}", n: 435, x: 217.500, flag: true}
  - id: stage.kind11
    label: s0436
    if: in136
    options: {path: "${input.in136}", out: "${output.out136}", n: 436, x: 218.000, flag: false}
  - id: stage.kind12
    label: s0437
    options: {path: "${input.in137}", out: "${output.out137}", n: 437, x: 218.500, flag: true}
  - id: stage.kind13
    label: s0438
    options: {path: "${input.in138}", out: "${output.out138}", n: 438, x: 219.000, flag: false}
  - id: stage.kind14
    label: s0439
    options: {path: "${input.in139}", out: "${output.out139}", n: 439, x: 219.500, flag: true}
  - id: stage.kind15
    label: s0440
    if: in140
    unless: in080
    options: {path: "${input.in140}", out: "${output.out140}", n: 440, x: 220.000, flag: false}
  - id: stage.kind16
    label: s0441
    options: {path: "${input.in141}", out: "${output.out141}", n: 441, x: 220.500, flag: true}
  - id: stage.kind0
    label: s0442
    options: {path: "${input.in142}", out: "${output.out142}", n: 442, x: 221.000, flag: false}
  - id: stage.kind1
    label: s0443
    options: {path: "${input.in143}", out: "${output.out143}", n: 443, x: 221.500, flag: true}
  - id: stage.kind2
    label: s0444
    if: in144
    options: {path: "${input.in144}", out: "${output.out144}", n: 444, x: 222.000, flag: false}
  - id: stage.kind3
    label: s0445
    unless: in115
    options: {path: "${input.in145}", out: "${output.out145}", n: 445, x: 222.500, flag: true}
  - id: stage.kind4
    label: s0446
    options: {path: "${input.in146}", out: "${output.out146}", n: 446, x: 223.000, flag: false}
  - id: stage.kind5
    label: s0447
    options: {path: "${input.in147}", out: "${output.out147}", n: 447, x: 223.500, flag: true}
  - id: stage.kind6
    label: s0448
    if: in148
    options: {path: "${input.in148}", out: "${output.out148}", n: 448, x: 224.000, flag: false}
  - id: stage.kind7
    label: s0449
    options: {path: "${input.in149}", out: "${output.out149}", n: 449, x: 224.500, flag: true}
  - id: stage.kind8
    label: s0450
    unless: in150
    options: {path: "${input.in150}", out: "${output.out150}", n: 450, x: 225.000, flag: false}
  - id: stage.kind9
    label: s0451
    options: {path: "${input.in151}", out: "${output.out151}", n: 451, x: 225.500, flag: true}
  - id: stage.kind10
    label: s0452
    if: in152
    options: {path: "${input.in152}", out: "${output.out152}", n: 452, x: 226.000, flag: false}
  - id: stage.kind11
    label: s0453
    options: {path: "${input.in153}", out: "${output.out153}", n: 453, x: 226.500, flag: true}
  - id: stage.kind12
    label: s0454
    options: {path: "${input.in154}", out: "${output.out154}", n: 454, x: 227.000, flag: false}
  - id: stage.kind13
    label: s0455
    unless: in185
    options: {path: "${input.in155}", out: "${output.out155}", n: 455, x: 227.500, flag: true}
  - id: stage.kind14
    label: s0456
    if: in156
    options: {path: "${input.in156}", out: "${output.out156}", n: 456, x: 228.000, flag: false}
  - id: stage.kind15
    label: s0457
    options: {path: "${input.in157}", out: "${output.out157}", n: 457, x: 228.500, flag: true}
  - id: stage.kind16
    label: s0458
    options: {path: "${input.in158}", out: "${output.out158}", n: 458, x: 229.000, flag: false}
  - id: stage.kind0
    label: s0459
    options: {path: "${input.in159}", out: "${output.out159}", n: 459, x: 229.500, flag: true}
  - id: stage.kind1
    label: s0460
    if: in160
    unless: in220
    options: {path: "${input.in160}", out: "${output.out160}", n: 460, x: 230.000, flag: false}
  - id: stage.kind2
    label: s0461
    options: {path: "${input.in161}", out: "${output.out161}", n: 461, x: 230.500, flag: true}
  - id: stage.kind3
    label: s0462
    options: {path: "${input.in162}", out: "${output.out162}", n: 462, x: 231.000, flag: false}
  - id: stage.kind4
    label: s0463
    options: {path: "${input.in163}", out: "${output.out163}", n: 463, x: 231.500, flag: true}
  - id: stage.kind5
    label: s0464
    if: in164
    options: {path: "${input.in164}", out: "${output.out164}", n: 464, x: 232.000, flag: false}
  - id: stage.kind6
    label: s0465
    unless: in255
    options: {path: "${input.in165}", out: "${output.out165}", n: 465, x: 232.500, flag: true}
  - id: stage.kind7
    label: s0466
    options: {path: "${input.in166}", out: "${output.out166}", n: 466, x: 233.000, flag: false}
  - id: stage.kind8
    label: s0467
    options: {path: "${input.in167}", out: "${output.out167}", n: 467, x: 233.500, flag: true}
  - id: stage.kind9
    label: s0468
    if: in168
    options: {path: "${input.in168}", out: "${output.out168}", n: 468, x: 234.000, flag: false}
  - id: stage.kind10
    label: s0469
    options: {path: "${input.in169}", out: "${output.out169}", n: 469, x: 234.500, flag: true}
  - id: stage.kind11
    label: s0470
    unless: in290
    options: {path: "${input.in170}", out: "${output.out170}", n: 470, x: 235.000, flag: false}
  - id: stage.kind12
    label: s0471
    options: {path: "${input.in171}", out: "${output.out171}", n: 471, x: 235.500, flag: true}
  - id: stage.kind13
    label: s0472
    if: in172
    options: {path: "${input.in172}", out: "${output.out172}", n: 472, x: 236.000, flag: false}
  - id: stage.kind14
    label: s0473
    options: {path: "${input.in173}", out: "${output.out173}", n: 473, x: 236.500, flag: true}
  - id: stage.kind15
    label: s0474
    options: {path: "${input.in174}", out: "${output.out174}", n: 474, x: 237.000, flag: false}
  - id: stage.kind16
    label: s0475
    unless: in025
    options: {path: "${input.in175}", out: "${output.out175}", n: 475, x: 237.500, flag: true}
  - id: stage.kind0
    label: s0476
    if: in176
    options: {path: "${input.in176}", out: "${output.out176}", n: 476, x: 238.000, flag: false}
  - id: stage.kind1
    label: s0477
    options: {path: "${input.in177}", out: "${output.out177}", n: 477, x: 238.500, flag: true}
  - id: stage.kind2
    label: s0478
    options: {path: "${input.in178}", out: "${output.out178}", n: 478, x: 239.000, flag: false}
  - id: stage.kind3
    label: s0479
    options: {path: "${input.in179}", out: "${output.out179}", n: 479, x: 239.500, flag: true}
  - id: stage.kind4
    label: s0480
    if: in180
    unless: in060
    options: {path: "${input.in180}", out: "${output.out180}", n: 480, x: 240.000, flag: false}
  - id: stage.kind5
    label: s0481
    options: {path: "${input.in181}", out: "${output.out181}", n: 481, x: 240.500, flag: true}
  - id: stage.kind6
    label: s0482
    options: {path: "${input.in182}", out: "${output.out182}", n: 482, x: 241.000, flag: false}
  - id: stage.kind7
    label: s0483
    options: {path: "${input.in183}", out: "${output.out183}", n: 483, x: 241.500, flag: true}
  - id: stage.kind8
    label: s0484
    if: in184
    options: {path: "${input.in184}", out: "${output.out184}", n: 484, x: 242.000, flag: false}
  - id: stage.kind9
    label: s0485
    unless: in095
    options: {path: "${input.in185}", out: "${output.out185}", n: 485, x: 242.500, flag: true}
  - id: stage.kind10
    label: s0486
    options: {path: "${input.in186}", out: "${output.out186}", n: 486, x: 243.000, flag: false}
  - id: stage.kind11
    label: s0487
    options: {path: "${input.in187}", out: "${output.out187}", n: 487, x: 243.500, flag: true}
  - id: stage.kind12
    label: s0488
    if: in188
    options: {path: "${input.in188}", out: "${output.out188}", n: 488, x: 244.000, flag: false}
  - id: stage.kind13
    label: s0489
    options: {path: "${input.in189}", out: "${output.out189}", n: 489, x: 244.500, flag: true}
  - id: stage.kind14
    label: s0490
    unless: in130
    options: {path: "${input.in190}", out: "${output.out190}", n: 490, x: 245.000, flag: false}
  - id: stage.kind15
    label: s0491
    options: {path: "${input.in191}", out: "${output.out191}", n: 491, x: 245.500, flag: true}
  - id: stage.kind16
    label: s0492
    if: in192
    options: {path: "${input.in192}", out: "${output.out192}", n: 492, x: 246.000, flag: false}
  - id: stage.kind0
    label: s0493
    options: {path: "${input.in193}", out: "${output.out193}", n: 493, x: 246.500, flag: true}
  - id: stage.kind1
    label: s0494
    options: {path: "${input.in194}", out: "${output.out194}", n: 494, x: 247.000, flag: false}
  - id: stage.kind2
    label: s0495
    unless: in165
    options: {path: "${input.in195}", out: "${output.out195}", n: 495, x: 247.500, flag: true}
  - id: stage.kind3
    label: s0496
    if: in196
    options: {path: "${input.in196}", out: "${output.out196}", n: 496, x: 248.000, flag: false}
  - id: stage.kind4
    label: s0497
    options: {path: "${input.in197}", out: "${output.out197}", n: 497, x: 248.500, flag: true}
  - id: stage.kind5
    label: s0498
    options: {path: "${input.in198}", out: "${output.out198}", n: 498, x: 249.000, flag: false}
  - id: stage.kind6
    label: s0499
    options: {path: "${input.in199}", out: "${output.out199}", n: 499, x: 249.500, flag: true}
  - id: stage.kind7
    label: s0500
    if: in200
    unless: in200
    options: {path: "${input.in200}", out: "${output.out200}", n: 500, x: 250.000, flag: false}
  - id: stage.kind8
    label: s0501
    options: {path: "${input.in201}", out: "${output.out201}", n: 501, x: 250.500, flag: true}
  - id: stage.kind9
    label: s0502
    options: {path: "${input.in202}", out: "${output.out202}", n: 502, x: 251.000, flag: false}
  - id: stage.kind10
    label: s0503
    options: {path: "${input.in203}", out: "${output.out203}", n: 503, x: 251.500, flag: true}
  - id: stage.kind11
    label: s0504
    if: in204
    options: {path: "${input.in204}", out: "${output.out204}", n: 504, x: 252.000, flag: false}
  - id: stage.kind12
    label: s0505
    unless: in235
    options: {path: "${input.in205}", out: "${output.out205}", n: 505, x: 252.500, flag: true}
  - id: stage.kind13
    label: s0506
    options: {path: "${input.in206}", out: "${output.out206}", n: 506, x: 253.000, flag: false}
  - id: stage.kind14
    label: s0507
    options: {path: "${input.in207}", out: "${output.out207}", n: 507, x: 253.500, flag: true}
  - id: stage.kind15
    label: s0508
    if: in208
    options: {path: "${input.in208}", out: "${output.out208}", n: 508, x: 254.000, flag: false}
  - id: stage.kind16
    label: s0509
    options: {path: "${input.in209}", out: "${output.out209}", n: 509, x: 254.500, flag: true}
  - id: stage.kind0
    label: s0510
    unless: in270
    options: {path: "${input.in210}", out: "${output.out210}", n: 510, x: 255.000, flag: false}
  - id: stage.kind1
    label: s0511
    options: {path: "${input.in211}", out: "${output.out211}", n: 511, x: 255.500, flag: true}
  - id: stage.kind2
    label: s0512
    if: in212
    options: {path: "${input.in212}", out: "${output.out212}", n: 512, x: 256.000, flag: false}
  - id: stage.kind3
    label: s0513
    options: {path: "${input.in213}", out: "${output.out213}", n: 513, x: 256.500, flag: true}
  - id: stage.kind4
    label: s0514
    options: {path: "${input.in214}", out: "${output.out214}", n: 514, x: 257.000, flag: false}
  - id: stage.kind5
    label: s0515
    unless: in005
    options: {path: "${input.in215}", out: "${output.out215}", n: 515, x: 257.500, flag: true}
  - id: stage.kind6
    label: s0516
    if: in216
    options: {path: "${input.in216}", out: "${output.out216}", n: 516, x: 258.000, flag: false}
  - id: stage.kind7
    label: s0517
    options: {path: "${input.in217}", out: "${output.out217}", n: 517, x: 258.500, flag: true}
  - id: stage.kind8
    label: s0518
    options: {path: "${input.in218}", out: "${output.out218}", n: 518, x: 259.000, flag: false}
  - id: stage.kind9
    label: s0519
    options: {path: "${input.in219}", out: "${output.out219}", n: 519, x: 259.500, flag: true}
  - id: stage.kind10
    label: s0520
    if: in220
    unless: in040
    options: {path: "${input.in220}", out: "${output.out220}", n: 520, x: 260.000, flag: false}
  - id: stage.kind11
    label: s0521
    options: {path: "${input.in221}", out: "${output.out221}", n: 521, x: 260.500, flag: true}
  - id: stage.kind12
    label: s0522
    options: {path: "${input.in222}", out: "${output.out222}", n: 522, x: 261.000, flag: false}
  - id: stage.kind13
    label: s0523
    options: {path: "${input.in223}", out: "${output.out223}", n: 523, x: 261.500, flag: true}
  - id: stage.kind14
    label: s0524
    if: in224
    options: {path: "${input.in224}", out: "${output.out224}", n: 524, x: 262.000, flag: false}
  - id: stage.kind15
    label: s0525
    unless: in075
    options: {path: "${input.in225}", out: "${output.out225}", n: 525, x: 262.500, flag: true}
  - id: stage.kind16
    label: s0526
    options: {path: "${input.in226}", out: "${output.out226}", n: 526, x: 263.000, flag: false}
  - id: stage.kind0
    label: s0527
    options: {path: "${input.in227}", out: "${output.out227}", n: 527, x: 263.500, flag: true}
  - id: stage.kind1
    label: s0528
    if: in228
    options: {path: "${input.in228}", out: "${output.out228}", n: 528, x: 264.000, flag: false}
  - id: stage.kind2
    label: s0529
    options: {path: "${input.in229}", out: "${output.out229}", n: 529, x: 264.500, flag: true}
  - id: stage.kind3
    label: s0530
    unless: in110
    options: {path: "${input.in230}", out: "${output.out230}", n: 530, x: 265.000, flag: false}
  - id: stage.kind4
    label: s0531
    options: {path: "${input.in231}", out: "${output.out231}", n: 531, x: 265.500, flag: true}
  - id: stage.kind5
    label: s0532
    if: in232
    options: {path: "${input.in232}", out: "${output.out232}", n: 532, x: 266.000, flag: false}
  - id: stage.kind6
    label: s0533
    options: {path: "${input.in233}", out: "${output.out233}", n: 533, x: 266.500, flag: true}
  - id: stage.kind7
    label: s0534
    options: {path: "${input.in234}", out: "${output.out234}", n: 534, x: 267.000, flag: false}
  - id: stage.kind8
    label: s0535
    unless: in145
    options: {path: "${input.in235}", out: "${output.out235}", n: 535, x: 267.500, flag: true}
  - id: stage.kind9
    label: s0536
    if: in236
    options: {path: "${input.in236}", out: "${output.out236}", n: 536, x: 268.000, flag: false}
  - id: stage.kind10
    label: s0537
    options: {path: "${input.in237}", out: "${output.out237}", n: 537, x: 268.500, flag: true}
  - id: stage.kind11
    label: s0538
    options: {path: "${input.in238}", out: "${output.out238}", n: 538, x: 269.000, flag: false}
  - id: stage.kind12
    label: s0539
    options: {path: "${input.in239}", out: "${output.out239}", n: 539, x: 269.500, flag: true}
  - id: stage.kind13
    label: s0540
    if: in240
    unless: in180
    options: {path: "${input.in240}", out: "${output.out240}", n: 540, x: 270.000, flag: false}
  - id: stage.kind14
    label: s0541
    options: {path: "${input.in241}", out: "${output.out241}", n: 541, x: 270.500, flag: true}
  - id: stage.kind15
    label: s0542
    options: {path: "${input.in242}", out: "${output.out242}", n: 542, x: 271.000, flag: false}
  - id: stage.kind16
    label: s0543
    options: {path: "${input.in243}", out: "${output.out243}", n: 543, x: 271.500, flag: true}
  - id: stage.kind0
    label: s0544
    if: in244
    options: {path: "${input.in244}", out: "${output.out244}", n: 544, x: 272.000, flag: false}
  - id: stage.kind1
    label: s0545
    unless: in215
    options: {path: "${input.in245}", out: "${output.out245}", n: 545, x: 272.500, flag: true}
  - id: stage.kind2
    label: s0546
    options: {path: "${input.in246}", out: "${output.out246}", n: 546, x: 273.000, flag: false}
  - id: stage.kind3
    label: s0547
    options: {path: "${input.in247}", out: "${output.out247}", n: 547, x: 273.500, flag: true}
  - id: stage.kind4
    label: s0548
    if: in248
    options: {path: "${input.in248}", out: "${output.out248}", n: 548, x: 274.000, flag: false}
  - id: stage.kind5
    label: s0549
    options: {path: "${input.in249}", out: "${output.out249}", n: 549, x: 274.500, flag: true}
  - id: stage.kind6
    label: s0550
    unless: in250
    options: {path: "${input.in250}", out: "${output.out250}", n: 550, x: 275.000, flag: false}
  - id: stage.kind7
    label: s0551
    options: {path: "${input.in251}", out: "${output.out251}", n: 551, x: 275.500, flag: true}
  - id: stage.kind8
    label: s0552
    if: in252
    options: {path: "${input.in252}", out: "${output.out252}", n: 552, x: 276.000, flag: false}
  - id: stage.kind9
    label: s0553
    options: {path: "${input.in253}", out: "${output.out253}", n: 553, x: 276.500, flag: true}
  - id: stage.kind10
    label: s0554
    options: {path: "${input.in254}", out: "${output.out254}", n: 554, x: 277.000, flag: false}
  - id: stage.kind11
    label: s0555
    unless: in285
    options: {path: "${input.in255}", out: "${output.out255}", n: 555, x: 277.500, flag: true}
  - id: stage.kind12
    label: s0556
    if: in256
    options: {path: "${input.in256}", out: "${output.out256}", n: 556, x: 278.000, flag: false}
  - id: stage.kind13
    label: s0557
    options: {path: "${input.in257}", out: "${output.out257}", n: 557, x: 278.500, flag: true}
  - id: stage.kind14
    label: s0558
    options: {path: "${input.in258}", out: "${output.out258}", n: 558, x: 279.000, flag: false}
  - id: stage.kind15
    label: s0559
    options: {path: "${input.in259}", out: "${output.out259}", n: 559, x: 279.500, flag: true}
  - id: stage.kind16
    label: s0560
    if: in260
    unless: in020
    options: {path: "${input.in260}", out: "${output.out260}", n: 560, x: 280.000, flag: false}
  - id: stage.kind0
    label: s0561
    options: {path: "${input.in261}", out: "${output.out261}", n: 561, x: 280.500, flag: true}
  - id: stage.kind1
    label: s0562
    options: {path: "${input.in262}", out: "${output.out262}", n: 562, x: 281.000, flag: false}
  - id: stage.kind2
    label: s0563
    options: {path: "${input.in263}", out: "${output.out263}", n: 563, x: 281.500, flag: true}
  - id: stage.kind3
    label: s0564
    if: in264
    options: {path: "${input.in264}", out: "${output.out264}", n: 564, x: 282.000, flag: false}
  - id: stage.kind4
    label: s0565
    unless: in055
    options: {path: "${input.in265}", out: "${output.out265}", n: 565, x: 282.500, flag: true}
  - id: stage.kind5
    label: s0566
    options: {path: "${input.in266}", out: "${output.out266}", n: 566, x: 283.000, flag: false}
  - id: stage.kind6
    label: s0567
    options: {path: "${input.in267}", out: "${output.out267}", n: 567, x: 283.500, flag: true}
  - id: stage.kind7
    label: s0568
    if: in268
    options: {path: "${input.in268}", out: "${output.out268}", n: 568, x: 284.000, flag: false}
  - id: stage.kind8
    label: s0569
    options: {path: "${input.in269}", out: "${output.out269}", n: 569, x: 284.500, flag: true}
  - id: stage.kind9
    label: s0570
    unless: in090
    options: {path: "${input.in270}", out: "${output.out270}", n: 570, x: 285.000, flag: false}
  - id: stage.kind10
    label: s0571
    options: {path: "${input.in271}", out: "${output.out271}", n: 571, x: 285.500, flag: true}
  - id: stage.kind11
    label: s0572
    if: in272
    options: {path: "${input.in272}", out: "${output.out272}", n: 572, x: 286.000, flag: false}
  - id: stage.kind12
    label: s0573
    options: {path: "${input.in273}", out: "${output.out273}", n: 573, x: 286.500, flag: true}
  - id: stage.kind13
    label: s0574
    options: {path: "${input.in274}", out: "${output.out274}", n: 574, x: 287.000, flag: false}
  - id: stage.kind14
    label: s0575
    unless: in125
    options: {path: "${input.in275}", out: "${output.out275}", n: 575, x: 287.500, flag: true}
  - id: stage.kind15
    label: s0576
    if: in276
    options: {path: "${input.in276}", out: "${output.out276}", n: 576, x: 288.000, flag: false}
  - id: stage.kind16
    label: s0577
    options: {path: "${input.in277}", out: "${output.out277}", n: 577, x: 288.500, flag: true}
  - id: stage.kind0
    label: s0578
    options: {path: "${input.in278}", out: "${output.out278}", n: 578, x: 289.000, flag: false}
  - id: stage.kind1
    label: s0579
    options: {path: "${input.in279}", out: "${output.out279}", n: 579, x: 289.500, flag: true}
  - id: stage.kind2
    label: s0580
    if: in280
    unless: in160
    options: {path: "${input.in280}", out: "${output.out280}", n: 580, x: 290.000, flag: false}
  - id: stage.kind3
    label: s0581
    options: {path: "${input.in281}", out: "${output.out281}", n: 581, x: 290.500, flag: true}
  - id: stage.kind4
    label: s0582
    options: {path: "${input.in282}", out: "${output.out282}", n: 582, x: 291.000, flag: false}
  - id: stage.kind5
    label: s0583
    options: {path: "${input.in283}", out: "${output.out283}", n: 583, x: 291.500, flag: true}
  - id: stage.kind6
    label: s0584
    if: in284
    options: {path: "${input.in284}", out: "${output.out284}", n: 584, x: 292.000, flag: false}
  - id: stage.kind7
    label: s0585
    unless: in195
    options: {path: "${input.in285}", out: "${output.out285}", n: 585, x: 292.500, flag: true}
  - id: stage.kind8
    label: s0586
    options: {path: "${input.in286}", out: "${output.out286}", n: 586, x: 293.000, flag: false}
  - id: stage.kind9
    label: s0587
    options: {path: "${input.in287}", out: "${output.out287}", n: 587, x: 293.500, flag: true}
  - id: stage.kind10
    label: s0588
    if: in288
    options: {path: "${input.in288}", out: "${output.out288}", n: 588, x: 294.000, flag: false}
  - id: stage.kind11
    label: s0589
    options: {path: "${input.in289}", out: "${output.out289}", n: 589, x: 294.500, flag: true}
  - id: stage.kind12
    label: s0590
    unless: in230
    options: {path: "${input.in290}", out: "${output.out290}", n: 590, x: 295.000, flag: false}
  - id: stage.kind13
    label: s0591
    options: {path: "${input.in291}", out: "${output.out291}", n: 591, x: 295.500, flag: true}
  - id: stage.kind14
    label: s0592
    if: in292
    options: {path: "${input.in292}", out: "${output.out292}", n: 592, x: 296.000, flag: false}
  - id: stage.kind15
    label: s0593
    options: {path: "${input.in293}", out: "${output.out293}", n: 593, x: 296.500, flag: true}
  - id: stage.kind16
    label: s0594
    options: {path: "${input.in294}", out: "${output.out294}", n: 594, x: 297.000, flag: false}
  - id: stage.kind0
    label: s0595
    unless: in265
    options: {path: "${input.in295}", out: "${output.out295}", n: 595, x: 297.500, flag: true}
  - id: stage.kind1
    label: s0596
    if: in296
    options: {path: "${input.in296}", out: "${output.out296}", n: 596, x: 298.000, flag: false}
  - id: stage.kind2
    label: s0597
    options: {path: "${input.in297}", out: "${output.out297}", n: 597, x: 298.500, flag: true}
  - id: stage.kind3
    label: s0598
    options: {path: "${input.in298}", out: "${output.out298}", n: 598, x: 299.000, flag: false}
  - id: stage.kind4
    label: s0599
    options: {path: "${input.in299}", out: "${output.out299}", n: 599, x: 299.500, flag: true}
  - id: stage.kind5
    label: s0600
    if: in000
    unless: in000
    options: {path: "${input.in000}", out: "${output.out000}", n: 600, x: 300.000, flag: false}
  - id: stage.kind6
    label: s0601
    options: {path: "${input.in001}", out: "${output.out001}", n: 601, x: 300.500, flag: true}
  - id: stage.kind7
    label: s0602
    options: {path: "${input.in002}", out: "${output.out002}", n: 602, x: 301.000, flag: false}
  - id: stage.kind8
    label: s0603
    options: {path: "${input.in003}", out: "${output.out003}", n: 603, x: 301.500, flag: true}
  - id: stage.kind9
    label: s0604
    if: in004
    options: {path: "${input.in004}", out: "${output.out004}", n: 604, x: 302.000, flag: false}
  - id: stage.kind10
    label: s0605
    unless: in035
    options: {path: "${input.in005}", out: "${output.out005}", n: 605, x: 302.500, flag: true}
  - id: stage.kind11
    label: s0606
    options: {path: "${input.in006}", out: "${output.out006}", n: 606, x: 303.000, flag: false}
  - id: stage.kind12
    label: s0607
    options: {path: "${input.in007}", out: "${output.out007}", n: 607, x: 303.500, flag: true}
  - id: stage.kind13
    label: s0608
    if: in008
    options: {path: "${input.in008}", out: "${output.out008}", n: 608, x: 304.000, flag: false}
  - id: stage.kind14
    label: s0609
    options: {path: "${input.in009}", out: "${output.out009}", n: 609, x: 304.500, flag: true}
  - id: stage.kind15
    label: s0610
    unless: in070
    options: {path: "${input.in010}", out: "${output.out010}", n: 610, x: 305.000, flag: false}
  - id: stage.kind16
    label: s0611
    options: {path: "${input.in011}", out: "${output.out011}", n: 611, x: 305.500, flag: true}
  - id: stage.kind0
    label: s0612
    if: in012
    options: {path: "${input.in012}", out: "${output.out012}", n: 612, x: 306.000, flag: false}
  - id: stage.kind1
    label: s0613
    options: {path: "${input.in013}", out: "${output.out013}", n: 613, x: 306.500, flag: true}
  - id: stage.kind2
    label: s0614
    options: {path: "${input.in014}", out: "${output.out014}", n: 614, x: 307.000, flag: false}
  - id: stage.kind3
    label: s0615
    unless: in105
    options: {path: "${input.in015}", out: "${output.out015}", n: 615, x: 307.500, flag: true}
  - id: stage.kind4
    label: s0616
    if: in016
    options: {path: "${input.in016}", out: "${output.out016}", n: 616, x: 308.000, flag: false}
  - id: stage.kind5
    label: s0617
    options: {path: "${input.in017}", out: "${output.out017}", n: 617, x: 308.500, flag: true}
  - id: stage.kind6
    label: s0618
    options: {path: "${input.in018}", out: "${output.out018}", n: 618, x: 309.000, flag: false}
  - id: stage.kind7
    label: s0619
    options: {path: "${input.in019}", out: "${output.out019}", n: 619, x: 309.500, flag: true}
  - id: stage.kind8
    label: s0620
    if: in020
    unless: in140
    options: {path: "${input.in020}", out: "${output.out020}", n: 620, x: 310.000, flag: false}
  - id: stage.kind9
    label: s0621
    options: {path: "${input.in021}", out: "${output.out021}", n: 621, x: 310.500, flag: true}
  - id: stage.kind10
    label: s0622
    options: {path: "${input.in022}", out: "${output.out022}", n: 622, x: 311.000, flag: false}
  - id: stage.kind11
    label: s0623
    options: {path: "${input.in023}", out: "${output.out023}", n: 623, x: 311.500, flag: true}
  - id: stage.kind12
    label: s0624
    if: in024
    options: {path: "${input.in024}", out: "${output.out024}", n: 624, x: 312.000, flag: false}
  - id: stage.kind13
    label: s0625
    unless: in175
    options: {path: "${input.in025}", out: "${output.out025}", n: 625, x: 312.500, flag: true}
  - id: stage.kind14
    label: s0626
    options: {path: "${input.in026}", out: "${output.out026}", n: 626, x: 313.000, flag: false}
  - id: stage.kind15
    label: s0627
    options: {path: "${input.in027}", out: "${output.out027}", n: 627, x: 313.500, flag: true}
  - id: stage.kind16
    label: s0628
    if: in028
    options: {path: "${input.in028}", out: "${output.out028}", n: 628, x: 314.000, flag: false}
  - id: stage.kind0
    label: s0629
    options: {path: "${input.in029}", out: "${output.out029}", n: 629, x: 314.500, flag: true}
  - id: stage.kind1
    label: s0630
    unless: in210
    options: {path: "${input.in030}", out: "${output.out030}", n: 630, x: 315.000, flag: false}
  - id: stage.kind2
    label: s0631
    options: {path: "${input.in031}", out: "${output.out031}", n: 631, x: 315.500, flag: true}
  - id: stage.kind3
    label: s0632
    if: in032
    options: {path: "${input.in032}", out: "${output.out032}", n: 632, x: 316.000, flag: false}
  - id: stage.kind4
    label: s0633
    options: {path: "${input.in033}", out: "${output.out033}", n: 633, x: 316.500, flag: true}
  - id: stage.kind5
    label: s0634
    options: {path: "${input.in034}", out: "${output.out034}", n: 634, x: 317.000, flag: false}
  - id: stage.kind6
    label: s0635
    unless: in245
    options: {path: "${input.in035}", out: "${output.out035}", n: 635, x: 317.500, flag: true}
  - id: stage.kind7
    label: s0636
    if: in036
    options: {path: "${input.in036}", out: "${output.out036}", n: 636, x: 318.000, flag: false}
  - id: stage.kind8
    label: s0637
    options: {path: "${input.in037}", out: "${output.out037}", n: 637, x: 318.500, flag: true}
  - id: stage.kind9
    label: s0638
    options: {path: "${input.in038}", out: "${output.out038}", n: 638, x: 319.000, flag: false}
  - id: stage.kind10
    label: s0639
    options: {path: "${input.in039}", out: "${output.out039}", n: 639, x: 319.500, flag: true}
  - id: stage.kind11
    label: s0640
    if: in040
    unless: in280
    options: {path: "${input.in040}", out: "${output.out040}", n: 640, x: 320.000, flag: false}
  - id: stage.kind12
    label: s0641
    options: {path: "${input.in041}", out: "${output.out041}", n: 641, x: 320.500, flag: true}
  - id: stage.kind13
    label: s0642
    options: {path: "${input.in042}", out: "${output.out042}", n: 642, x: 321.000, flag: false}
  - id: stage.kind14
    label: s0643
    options: {path: "${input.in043}", out: "${output.out043}", n: 643, x: 321.500, flag: true}
  - id: stage.kind15
    label: s0644
    if: in044
    options: {path: "${input.in044}", out: "${output.out044}", n: 644, x: 322.000, flag: false}
  - id: stage.kind16
    label: s0645
    unless: in015
    options: {path: "${input.in045}", out: "${output.out045}", n: 645, x: 322.500, flag: true}
  - id: stage.kind0
    label: s0646
    options: {path: "${input.in046}", out: "${output.out046}", n: 646, x: 323.000, flag: false}
  - id: stage.kind1
    label: s0647
    options: {path: "${input.in047}", out: "${output.out047}", n: 647, x: 323.500, flag: true}
  - id: stage.kind2
    label: s0648
    if: in048
    options: {path: "${input.in048}", out: "${output.out048}", n: 648, x: 324.000, flag: false}
  - id: stage.kind3
    label: s0649
    options: {path: "${input.in049}", out: "${output.out049}", n: 649, x: 324.500, flag: true}
  - id: stage.kind4
    label: s0650
    unless: in050
    options: {path: "${input.in050}", out: "${output.out050}", n: 650, x: 325.000, flag: false}
  - id: stage.kind5
    label: s0651
    options: {path: "${input.in051}", out: "${output.out051}", n: 651, x: 325.500, flag: true}
  - id: stage.kind6
    label: s0652
    if: in052
    options: {path: "${input.in052}", out: "${output.out052}", n: 652, x: 326.000, flag: false}
  - id: stage.kind7
    label: s0653
    options: {path: "${input.in053}", out: "${output.out053}", n: 653, x: 326.500, flag: true}
  - id: stage.kind8
    label: s0654
    options: {path: "${input.in054}", out: "${output.out054}", n: 654, x: 327.000, flag: false}
  - id: stage.kind9
    label: s0655
    unless: in085
    options: {path: "${input.in055}", out: "${output.out055}", n: 655, x: 327.500, flag: true}
  - id: stage.kind10
    label: s0656
    if: in056
    options: {path: "${input.in056}", out: "${output.out056}", n: 656, x: 328.000, flag: false}
  - id: stage.kind11
    label: s0657
    options: {path: "${input.in057}", out: "${output.out057}", n: 657, x: 328.500, flag: true}
  - id: stage.kind12
    label: s0658
    options: {path: "${input.in058}", out: "${output.out058}", n: 658, x: 329.000, flag: false}
  - id: stage.kind13
    label: s0659
    options: {path: "${input.in059}", out: "${output.out059}", n: 659, x: 329.500, flag: true}
  - id: stage.kind14
    label: s0660
    if: in060
    unless: in120
    options: {path: "${input.in060}", out: "${output.out060}", n: 660, x: 330.000, flag: false}
  - id: stage.kind15
    label: s0661
    options: {path: "${input.in061}", out: "${output.out061}", n: 661, x: 330.500, flag: true}
  - id: stage.kind16
    label: s0662
    options: {path: "${input.in062}", out: "${output.out062}", n: 662, x: 331.000, flag: false}
  - id: stage.kind0
    label: s0663
    options: {path: "${input.in063}", out: "${output.out063}", n: 663, x: 331.500, flag: true}
  - id: stage.kind1
    label: s0664
    if: in064
    options: {path: "${input.in064}", out: "${output.out064}", n: 664, x: 332.000, flag: false}
  - id: stage.kind2
    label: s0665
    unless: in155
    options: {path: "${input.in065}", out: "${output.out065}", n: 665, x: 332.500, flag: true}
  - id: stage.kind3
    label: s0666
    options: {path: "${input.in066}", out: "${output.out066}", n: 666, x: 333.000, flag: false}
  - id: stage.kind4
    label: s0667
    options: {path: "${input.in067}", out: "${output.out067}", n: 667, x: 333.500, flag: true}
  - id: stage.kind5
    label: s0668
    if: in068
    options: {path: "${input.in068}", out: "${output.out068}", n: 668, x: 334.000, flag: false}
  - id: stage.kind6
    label: s0669
    options: {path: "${input.in069}", out: "${output.out069}", n: 669, x: 334.500, flag: true}
  - id: stage.kind7
    label: s0670
    unless: in190
    options: {path: "${input.in070}", out: "${output.out070}", n: 670, x: 335.000, flag: false}
  - id: stage.kind8
    label: s0671
    options: {path: "${input.in071}", out: "${output.out071}", n: 671, x: 335.500, flag: true}
  - id: stage.kind9
    label: s0672
    if: in072
    options: {path: "${input.in072}", out: "${output.out072}", n: 672, x: 336.000, flag: false}
  - id: stage.kind10
    label: s0673
    options: {path: "${input.in073}", out: "${output.out073}", n: 673, x: 336.500, flag: true}
  - id: stage.kind11
    label: s0674
    options: {path: "${input.in074}", out: "${output.out074}", n: 674, x: 337.000, flag: false}
  - id: stage.kind12
    label: s0675
    unless: in225
    options: {path: "${input.in075}", out: "${output.out075}", n: 675, x: 337.500, flag: true}
  - id: stage.kind13
    label: s0676
    if: in076
    options: {path: "${input.in076}", out: "${output.out076}", n: 676, x: 338.000, flag: false}
  - id: stage.kind14
    label: s0677
    options: {path: "${input.in077}", out: "${output.out077}", n: 677, x: 338.500, flag: true}
  - id: stage.kind15
    label: s0678
    options: {path: "${input.in078}", out: "${output.out078}", n: 678, x: 339.000, flag: false}
  - id: stage.kind16
    label: s0679
    options: {path: "${input.in079}", out: "${output.out079}", n: 679, x: 339.500, flag: true}
  - id: stage.kind0
    label: s0680
    if: in080
    unless: in260
    options: {path: "${input.in080}", out: "${output.out080}", n: 680, x: 340.000, flag: false}
  - id: stage.kind1
    label: s0681
    options: {path: "${input.in081}", out: "${output.out081}", n: 681, x: 340.500, flag: true}
  - id: stage.kind2
    label: s0682
    options: {path: "${input.in082}", out: "${output.out082}", n: 682, x: 341.000, flag: false}
  - id: stage.kind3
    label: s0683
    options: {path: "${input.in083}", out: "${output.out083}", n: 683, x: 341.500, flag: true}
  - id: stage.kind4
    label: s0684
    if: in084
    options: {path: "${input.in084}", out: "${output.out084}", n: 684, x: 342.000, flag: false}
  - id: stage.kind5
    label: s0685
    unless: in295
    options: {path: "${input.in085}", out: "${output.out085}", n: 685, x: 342.500, flag: true}
  - id: stage.kind6
    label: s0686
    options: {path: "${input.in086}", out: "${output.out086}", n: 686, x: 343.000, flag: false}
  - id: stage.kind7
    label: s0687
    options: {path: "${input.in087}", out: "${output.out087}", n: 687, x: 343.500, flag: true}
  - id: stage.kind8
    label: s0688
    if: in088
    options: {path: "${input.in088}", out: "${output.out088}", n: 688, x: 344.000, flag: false}
  - id: stage.kind9
    label: s0689
    options: {path: "${input.in089}", out: "${output.out089}", n: 689, x: 344.500, flag: true}
  - id: stage.kind10
    label: s0690
    unless: in030
    options: {path: "${input.in090}", out: "${output.out090}", n: 690, x: 345.000, flag: false}
  - id: stage.kind11
    label: s0691
    options: {path: "${input.in091}", out: "${output.out091}", n: 691, x: 345.500, flag: true}
  - id: stage.kind12
    label: s0692
    if: in092
    options: {path: "${input.in092}", out: "${output.out092}", n: 692, x: 346.000, flag: false}
  - id: stage.kind13
    label: s0693
    options: {path: "${input.in093}", out: "${output.out093}", n: 693, x: 346.500, flag: true}
  - id: stage.kind14
    label: s0694
    options: {path: "${input.in094}", out: "${output.out094}", n: 694, x: 347.000, flag: false}
  - id: stage.kind15
    label: s0695
    unless: in065
    options: {path: "${input.in095}", out: "${output.out095}", n: 695, x: 347.500, flag: true}
  - id: stage.kind16
    label: s0696
    if: in096
    options: {path: "${input.in096}", out: "${output.out096}", n: 696, x: 348.000, flag: false}
  - id: stage.kind0
    label: s0697
    options: {path: "${input.in097}", out: "${output.out097}", n: 697, x: 348.500, flag: true}
  - id: stage.kind1
    label: s0698
    options: {path: "${input.in098}", out: "${output.out098}", n: 698, x: 349.000, flag: false}
  - id: stage.kind2
    label: s0699
    options: {path: "${input.in099}", out: "${output.out099}", n: 699, x: 349.500, flag: true}
  - id: stage.kind3
    label: s0700
    if: in100
    unless: in100
    options: {path: "${input.in100}", out: "${output.out100}", n: 700, x: 350.000, flag: false}
  - id: stage.kind4
    label: s0701
    options: {path: "${input.in101}", out: "${output.out101}", n: 701, x: 350.500, flag: true}
  - id: stage.kind5
    label: s0702
    options: {path: "${input.in102}", out: "${output.out102}", n: 702, x: 351.000, flag: false}
  - id: stage.kind6
    label: s0703
    options: {path: "${input.in103}", out: "${output.out103}", n: 703, x: 351.500, flag: true}
  - id: stage.kind7
    label: s0704
    if: in104
    options: {path: "${input.in104}", out: "${output.out104}", n: 704, x: 352.000, flag: false}
  - id: stage.kind8
    label: s0705
    unless: in135
    options: {path: "${input.in105}", out: "${output.out105}", n: 705, x: 352.500, flag: true}
  - id: stage.kind9
    label: s0706
    options: {path: "${input.in106}", out: "${output.out106}", n: 706, x: 353.000, flag: false}
  - id: stage.kind10
    label: s0707
    options: {path: "${input.in107}", out: "${output.out107}", n: 707, x: 353.500, flag: true}
  - id: stage.kind11
    label: s0708
    if: in108
    options: {path: "${input.in108}", out: "${output.out108}", n: 708, x: 354.000, flag: false}
  - id: stage.kind12
    label: s0709
    options: {path: "${input.in109}", out: "${output.out109}", n: 709, x: 354.500, flag: true}
  - id: stage.kind13
    label: s0710
    unless: in170
    options: {path: "${input.in110}", out: "${output.out110}", n: 710, x: 355.000, flag: false}
  - id: stage.kind14
    label: s0711
    options: {path: "${input.in111}", out: "${output.out111}", n: 711, x: 355.500, flag: true}
  - id: stage.kind15
    label: s0712
    if: in112
    options: {path: "${input.in112}", out: "${output.out112}", n: 712, x: 356.000, flag: false}
  - id: stage.kind16
    label: s0713
    options: {path: "${input.in113}", out: "${output.out113}", n: 713, x: 356.500, flag: true}
  - id: stage.kind0
    label: s0714
    options: {path: "${input.in114}", out: "${output.out114}", n: 714, x: 357.000, flag: false}
  - id: stage.kind1
    label: s0715
    unless: in205
    options: {path: "${input.in115}", out: "${output.out115}", n: 715, x: 357.500, flag: true}
  - id: stage.kind2
    label: s0716
    if: in116
    options: {path: "${input.in116}", out: "${output.out116}", n: 716, x: 358.000, flag: false}
  - id: stage.kind3
    label: s0717
    options: {path: "${input.in117}", out: "${output.out117}", n: 717, x: 358.500, flag: true}
  - id: stage.kind4
    label: s0718
    options: {path: "${input.in118}", out: "${output.out118}", n: 718, x: 359.000, flag: false}
  - id: stage.kind5
    label: s0719
    options: {path: "${input.in119}", out: "${output.out119}", n: 719, x: 359.500, flag: true}
  - id: stage.kind6
    label: s0720
    if: in120
    unless: in240
    options: {path: "${input.in120}", out: "${output.out120}", n: 720, x: 360.000, flag: false}
  - id: stage.kind7
    label: s0721
    options: {path: "${input.in121}", out: "${output.out121}", n: 721, x: 360.500, flag: true}
  - id: stage.kind8
    label: s0722
    options: {path: "${input.in122}", out: "${output.out122}", n: 722, x: 361.000, flag: false}
  - id: stage.kind9
    label: s0723
    options: {path: "${input.in123}", out: "${output.out123}", n: 723, x: 361.500, flag: true}
  - id: stage.kind10
    label: s0724
    if: in124
    options: {path: "${input.in124}", out: "${output.out124}", n: 724, x: 362.000, flag: false}
  - id: stage.kind11
    label: s0725
    unless: in275
    options: {path: "${input.in125}", out: "${output.out125}", n: 725, x: 362.500, flag: true}
  - id: stage.kind12
    label: s0726
    options: {path: "${input.in126}", out: "${output.out126}", n: 726, x: 363.000, flag: false}
  - id: stage.kind13
    label: s0727
    options: {path: "${input.in127}", out: "${output.out127}", n: 727, x: 363.500, flag: true}
  - id: stage.kind14
    label: s0728
    if: in128
    options: {path: "${input.in128}", out: "${output.out128}", n: 728, x: 364.000, flag: false}
  - id: stage.kind15
    label: s0729
    options: {path: "${input.in129}", out: "${output.out129}", n: 729, x: 364.500, flag: true}
  - id: stage.kind16
    label: s0730
    unless: in010
    options: {path: "${input.in130}", out: "${output.out130}", n: 730, x: 365.000, flag: false}
  - id: stage.kind0
    label: s0731
    options: {path: "${input.in131}", out: "${output.out131}", n: 731, x: 365.500, flag: true}
  - id: stage.kind1
    label: s0732
    if: in132
    options: {path: "${input.in132}", out: "${output.out132}", n: 732, x: 366.000, flag: false}
  - id: stage.kind2
    label: s0733
    options: {path: "${input.in133}", out: "${output.out133}", n: 733, x: 366.500, flag: true}
  - id: stage.kind3
    label: s0734
    options: {path: "${input.in134}", out: "${output.out134}", n: 734, x: 367.000, flag: false}
  - id: stage.kind4
    label: s0735
    unless: in045
    options: {path: "${input.in135}", out: "${output.out135}", n: 735, x: 367.500, flag: true}
  - id: stage.kind5
    label: s0736
    if: in136
    options: {path: "${input.in136}", out: "${output.out136}", n: 736, x: 368.000, flag: false}
  - id: stage.kind6
    label: s0737
    options: {path: "${input.in137}", out: "${output.out137}", n: 737, x: 368.500, flag: true}
  - id: stage.kind7
    label: s0738
    options: {path: "${input.in138}", out: "${output.out138}", n: 738, x: 369.000, flag: false}
  - id: stage.kind8
    label: s0739
    options: {path: "${input.in139}", out: "${output.out139}", n: 739, x: 369.500, flag: true}
  - id: stage.kind9
    label: s0740
    if: in140
    unless: in080
    options: {path: "${input.in140}", out: "${output.out140}", n: 740, x: 370.000, flag: false}
  - id: stage.kind10
    label: s0741
    options: {path: "${input.in141}", out: "${output.out141}", n: 741, x: 370.500, flag: true}
  - id: stage.kind11
    label: s0742
    options: {path: "${input.in142}", out: "${output.out142}", n: 742, x: 371.000, flag: false}
  - id: stage.kind12
    label: s0743
    options: {path: "${input.in143}", out: "${output.out143}", n: 743, x: 371.500, flag: true}
  - id: stage.kind13
    label: s0744
    if: in144
    options: {path: "${input.in144}", out: "${output.out144}", n: 744, x: 372.000, flag: false}
  - id: stage.kind14
    label: s0745
    unless: in115
    options: {path: "${input.in145}", out: "${output.out145}", n: 745, x: 372.500, flag: true}
  - id: stage.kind15
    label: s0746
    options: {path: "${input.in146}", out: "${output.out146}", n: 746, x: 373.000, flag: false}
  - id: stage.kind16
    label: s0747
    options: {path: "${input.in147}", out: "${output.out147}", n: 747, x: 373.500, flag: true}
  - id: stage.kind0
    label: s0748
    if: in148
    options: {path: "${input.in148}", out: "${output.out148}", n: 748, x: 374.000, flag: false}
  - id: stage.kind1
    label: s0749
    options: {path: "${input.in149}", out: "${output.out149}", n: 749, x: 374.500, flag: true}
  - id: stage.kind2
    label: s0750
    unless: in150
    options: {path: "${input.in150}", out: "${output.out150}", n: 750, x: 375.000, flag: false}
  - id: stage.kind3
    label: s0751
    options: {path: "${input.in151}", out: "${output.out151}", n: 751, x: 375.500, flag: true}
  - id: stage.kind4
    label: s0752
    if: in152
    options: {path: "${input.in152}", out: "${output.out152}", n: 752, x: 376.000, flag: false}
  - id: stage.kind5
    label: s0753
    options: {path: "${input.in153}", out: "${output.out153}", n: 753, x: 376.500, flag: true}
  - id: stage.kind6
    label: s0754
    options: {path: "${input.in154}", out: "${output.out154}", n: 754, x: 377.000, flag: false}
  - id: stage.kind7
    label: s0755
    unless: in185
    options: {path: "${input.in155}", out: "${output.out155}", n: 755, x: 377.500, flag: true}
  - id: stage.kind8
    label: s0756
    if: in156
    options: {path: "${input.in156}", out: "${output.out156}", n: 756, x: 378.000, flag: false}
  - id: stage.kind9
    label: s0757
    options: {path: "${input.in157}", out: "${output.out157}", n: 757, x: 378.500, flag: true}
  - id: stage.kind10
    label: s0758
    options: {path: "${input.in158}", out: "${output.out158}", n: 758, x: 379.000, flag: false}
  - id: stage.kind11
    label: s0759
    options: {path: "${input.in159}", out: "${output.out159}", n: 759, x: 379.500, flag: true}
  - id: stage.kind12
    label: s0760
    if: in160
    unless: in220
    options: {path: "${input.in160}", out: "${output.out160}", n: 760, x: 380.000, flag: false}
  - id: stage.kind13
    label: s0761
    options: {path: "${input.in161}", out: "${output.out161}", n: 761, x: 380.500, flag: true}
  - id: stage.kind14
    label: s0762
    options: {path: "${input.in162}", out: "${output.out162}", n: 762, x: 381.000, flag: false}
  - id: stage.kind15
    label: s0763
    options: {path: "${input.in163}", out: "${output.out163}", n: 763, x: 381.500, flag: true}
  - id: stage.kind16
    label: s0764
    if: in164
    options: {path: "${input.in164}", out: "${output.out164}", n: 764, x: 382.000, flag: false}
  - id: stage.kind0
    label: s0765
    unless: in255
    options: {path: "${input.in165}", out: "${output.out165}", n: 765, x: 382.500, flag: true}
  - id: stage.kind1
    label: s0766
    options: {path: "${input.in166}", out: "${output.out166}", n: 766, x: 383.000, flag: false}
  - id: stage.kind2
    label: s0767
    options: {path: "${input.in167}", out: "${output.out167}", n: 767, x: 383.500, flag: true}
  - id: stage.kind3
    label: s0768
    if: in168
    options: {path: "${input.in168}", out: "${output.out168}", n: 768, x: 384.000, flag: false}
  - id: stage.kind4
    label: s0769
    options: {path: "${input.in169}", out: "${output.out169}", n: 769, x: 384.500, flag: true}
  - id: stage.kind5
    label: s0770
    unless: in290
    options: {path: "${input.in170}", out: "${output.out170}", n: 770, x: 385.000, flag: false}
  - id: stage.kind6
    label: s0771
    options: {path: "${input.in171}", out: "${output.out171}", n: 771, x: 385.500, flag: true}
  - id: stage.kind7
    label: s0772
    if: in172
    options: {path: "${input.in172}", out: "${output.out172}", n: 772, x: 386.000, flag: false}
  - id: stage.kind8
    label: s0773
    options: {path: "${input.in173}", out: "${output.out173}", n: 773, x: 386.500, flag: true}
  - id: stage.kind9
    label: s0774
    options: {path: "${input.in174}", out: "${output.out174}", n: 774, x: 387.000, flag: false}
  - id: stage.kind10
    label: s0775
    unless: in025
    options: {path: "${input.in175}", out: "${output.out175}", n: 775, x: 387.500, flag: true}
  - id: stage.kind11
    label: s0776
    if: in176
    options: {path: "${input.in176}", out: "${output.out176}", n: 776, x: 388.000, flag: false}
  - id: stage.kind12
    label: s0777
    options: {path: "${input.in177}", out: "${output.out177}", n: 777, x: 388.500, flag: true}
  - id: stage.kind13
    label: s0778
    options: {path: "${input.in178}", out: "${output.out178}", n: 778, x: 389.000, flag: false}
  - id: stage.kind14
    label: s0779
    options: {path: "${input.in179}", out: "${output.out179}", n: 779, x: 389.500, flag: true}
  - id: stage.kind15
    label: s0780
    if: in180
    unless: in060
    options: {path: "${input.in180}", out: "${output.out180}", n: 780, x: 390.000, flag: false}
  - id: stage.kind16
    label: s0781
    options: {path: "${input.in181}", out: "${output.out181}", n: 781, x: 390.500, flag: true}
  - id: stage.kind0
    label: s0782
    options: {path: "${input.in182}", out: "${output.out182}", n: 782, x: 391.000, flag: false}
  - id: stage.kind1
    label: s0783
    options: {path: "${input.in183}", out: "${output.out183}", n: 783, x: 391.500, flag: true}
  - id: stage.kind2
    label: s0784
    if: in184
    options: {path: "${input.in184}", out: "${output.out184}", n: 784, x: 392.000, flag: false}
  - id: stage.kind3
    label: s0785
    unless: in095
    options: {path: "${input.in185}", out: "${output.out185}", n: 785, x: 392.500, flag: true}
  - id: stage.kind4
    label: s0786
    options: {path: "${input.in186}", out: "${output.out186}", n: 786, x: 393.000, flag: false}
  - id: stage.kind5
    label: s0787
    options: {path: "${input.in187}", out: "${output.out187}", n: 787, x: 393.500, flag: true}
  - id: stage.kind6
    label: s0788
    if: in188
    options: {path: "${input.in188}", out: "${output.out188}", n: 788, x: 394.000, flag: false}
  - id: stage.kind7
    label: s0789
    options: {path: "${input.in189}", out: "${output.out189}", n: 789, x: 394.500, flag: true}
  - id: stage.kind8
    label: s0790
    unless: in130
    options: {path: "${input.in190}", out: "${output.out190}", n: 790, x: 395.000, flag: false}
  - id: stage.kind9
    label: s0791
    options: {path: "${input.in191}", out: "${output.out191}", n: 791, x: 395.500, flag: true}
  - id: stage.kind10
    label: s0792
    if: in192
    options: {path: "${input.in192}", out: "${output.out192}", n: 792, x: 396.000, flag: false}
  - id: stage.kind11
    label: s0793
    options: {path: "${input.in193}", out: "${output.out193}", n: 793, x: 396.500, flag: true}
  - id: stage.kind12
    label: s0794
    options: {path: "${input.in194}", out: "${output.out194}", n: 794, x: 397.000, flag: false}
  - id: stage.kind13
    label: s0795
    unless: in165
    options: {path: "${input.in195}", out: "${output.out195}", n: 795, x: 397.500, flag: true}
  - id: stage.kind14
    label: s0796
    if: in196
    options: {path: "${input.in196}", out: "${output.out196}", n: 796, x: 398.000, flag: false}
  - id: stage.kind15
    label: s0797
    options: {path: "${input.in197}", out: "${output.out197}", n: 797, x: 398.500, flag: true}
  - id: stage.kind16
    label: s0798
    options: {path: "${input.in198}", out: "${output.out198}", n: 798, x: 399.000, flag: false}
  - id: stage.kind0
    label: s0799
    options: {path: "${input.in199}", out: "${output.out199}", n: 799, x: 399.500, flag: true}
  - id: stage.kind1
    label: s0800
    if: in200
    unless: in200
    options: {path: "${input.in200}", out: "${output.out200}", n: 800, x: 400.000, flag: false}
  - id: stage.kind2
    label: s0801
    options: {path: "${input.in201}", out: "${output.out201}", n: 801, x: 400.500, flag: true}
  - id: stage.kind3
    label: s0802
    options: {path: "${input.in202}", out: "${output.out202}", n: 802, x: 401.000, flag: false}
  - id: stage.kind4
    label: s0803
    options: {path: "${input.in203}", out: "${output.out203}", n: 803, x: 401.500, flag: true}
  - id: stage.kind5
    label: s0804
    if: in204
    options: {path: "${input.in204}", out: "${output.out204}", n: 804, x: 402.000, flag: false}
  - id: stage.kind6
    label: s0805
    unless: in235
    options: {path: "${input.in205}", out: "${output.out205}", n: 805, x: 402.500, flag: true}
  - id: stage.kind7
    label: s0806
    options: {path: "${input.in206}", out: "${output.out206}", n: 806, x: 403.000, flag: false}
  - id: stage.kind8
    label: s0807
    options: {path: "${input.in207}", out: "${output.out207}", n: 807, x: 403.500, flag: true}
  - id: stage.kind9
    label: s0808
    if: in208
    options: {path: "${input.in208}", out: "${output.out208}", n: 808, x: 404.000, flag: false}
  - id: stage.kind10
    label: s0809
    options: {path: "${input.in209}", out: "${output.out209}", n: 809, x: 404.500, flag: true}
  - id: stage.kind11
    label: s0810
    unless: in270
    options: {path: "${input.in210}", out: "${output.out210}", n: 810, x: 405.000, flag: false}
  - id: stage.kind12
    label: s0811
    options: {path: "${input.in211}", out: "${output.out211}", n: 811, x: 405.500, flag: true}
  - id: stage.kind13
    label: s0812
    if: in212
    options: {path: "${input.in212}", out: "${output.out212}", n: 812, x: 406.000, flag: false}
  - id: stage.kind14
    label: s0813
    options: {path: "${input.in213}", out: "${output.out213}", n: 813, x: 406.500, flag: true}
  - id: stage.kind15
    label: s0814
    options: {path: "${input.in214}", out: "${output.out214}", n: 814, x: 407.000, flag: false}
  - id: stage.kind16
    label: s0815
    unless: in005
    options: {path: "${input.in215}", out: "${output.out215}", n: 815, x: 407.500, flag: true}
  - id: stage.kind0
    label: s0816
    if: in216
    options: {path: "${input.in216}", out: "${output.out216}", n: 816, x: 408.000, flag: false}
  - id: stage.kind1
    label: s0817
    options: {path: "${input.in217}", out: "${output.out217}", n: 817, x: 408.500, flag: true}
  - id: stage.kind2
    label: s0818
    options: {path: "${input.in218}", out: "${output.out218}", n: 818, x: 409.000, flag: false}
  - id: stage.kind3
    label: s0819
    options: {path: "${input.in219}", out: "${output.out219}", n: 819, x: 409.500, flag: true}
  - id: stage.kind4
    label: s0820
    if: in220
    unless: in040
    options: {path: "${input.in220}", out: "${output.out220}", n: 820, x: 410.000, flag: false}
  - id: stage.kind5
    label: s0821
    options: {path: "${input.in221}", out: "${output.out221}", n: 821, x: 410.500, flag: true}
  - id: stage.kind6
    label: s0822
    options: {path: "${input.in222}", out: "${output.out222}", n: 822, x: 411.000, flag: false}
  - id: stage.kind7
    label: s0823
    options: {path: "${input.in223}", out: "${output.out223}", n: 823, x: 411.500, flag: true}
  - id: stage.kind8
    label: s0824
    if: in224
    options: {path: "${input.in224}", out: "${output.out224}", n: 824, x: 412.000, flag: false}
  - id: stage.kind9
    label: s0825
    unless: in075
    options: {path: "${input.in225}", out: "${output.out225}", n: 825, x: 412.500, flag: true}
  - id: stage.kind10
    label: s0826
    options: {path: "${input.in226}", out: "${output.out226}", n: 826, x: 413.000, flag: false}
  - id: stage.kind11
    label: s0827
    options: {path: "${input.in227}", out: "${output.out227}", n: 827, x: 413.500, flag: true}
  - id: stage.kind12
    label: s0828
    if: in228
    options: {path: "${input.in228}", out: "${output.out228}", n: 828, x: 414.000, flag: false}
  - id: stage.kind13
    label: s0829
    options: {path: "${input.in229}", out: "${output.out229}", n: 829, x: 414.500, flag: true}
  - id: stage.kind14
    label: s0830
    unless: in110
    options: {path: "${input.in230}", out: "${output.out230}", n: 830, x: 415.000, flag: false}
  - id: stage.kind15
    label: s0831
    options: {path: "${input.in231}", out: "${output.out231}", n: 831, x: 415.500, flag: true}
  - id: stage.kind16
    label: s0832
    if: in232
    options: {path: "${input.in232}", out: "${output.out232}", n: 832, x: 416.000, flag: false}
  - id: stage.kind0
    label: s0833
    options: {path: "${input.in233}", out: "${output.out233}", n: 833, x: 416.500, flag: true}
  - id: stage.kind1
    label: s0834
    options: {path: "${input.in234}", out: "${output.out234}", n: 834, x: 417.000, flag: false}
  - id: stage.kind2
    label: s0835
    unless: in145
    options: {path: "${input.in235}", out: "${output.out235}", n: 835, x: 417.500, flag: true}
  - id: stage.kind3
    label: s0836
    if: in236
    options: {path: "${input.in236}", out: "${output.out236}", n: 836, x: 418.000, flag: false}
  - id: stage.kind4
    label: s0837
    options: {path: "${input.in237}", out: "${output.out237}", n: 837, x: 418.500, flag: true}
  - id: stage.kind5
    label: s0838
    options: {path: "${input.in238}", out: "${output.out238}", n: 838, x: 419.000, flag: false}
  - id: stage.kind6
    label: s0839
    options: {path: "${input.in239}", out: "${output.out239}", n: 839, x: 419.500, flag: true}
  - id: stage.kind7
    label: s0840
    if: in240
    unless: in180
    options: {path: "${input.in240}", out: "${output.out240}", n: 840, x: 420.000, flag: false}
  - id: stage.kind8
    label: s0841
    options: {path: "${input.in241}", out: "${output.out241}", n: 841, x: 420.500, flag: true}
  - id: stage.kind9
    label: s0842
    options: {path: "${input.in242}", out: "${output.out242}", n: 842, x: 421.000, flag: false}
  - id: stage.kind10
    label: s0843
    options: {path: "${input.in243}", out: "${output.out243}", n: 843, x: 421.500, flag: true}
  - id: stage.kind11
    label: s0844
    if: in244
    options: {path: "${input.in244}", out: "${output.out244}", n: 844, x: 422.000, flag: false}
  - id: stage.kind12
    label: s0845
    unless: in215
    options: {path: "${input.in245}", out: "${output.out245}", n: 845, x: 422.500, flag: true}
  - id: stage.kind13
    label: s0846
    options: {path: "${input.in246}", out: "${output.out246}", n: 846, x: 423.000, flag: false}
  - id: stage.kind14
    label: s0847
    options: {path: "${input.in247}", out: "${output.out247}", n: 847, x: 423.500, flag: true}
  - id: stage.kind15
    label: s0848
    if: in248
    options: {path: "${input.in248}", out: "${output.out248}", n: 848, x: 424.000, flag: false}
  - id: stage.kind16
    label: s0849
    options: {path: "${input.in249}", out: "${output.out249}", n: 849, x: 424.500, flag: true}
  - id: stage.kind0
    label: s0850
    unless: in250
    options: {path: "${input.in250}", out: "${output.out250}", n: 850, x: 425.000, flag: false}
  - id: stage.kind1
    label: s0851
    options: {path: "${input.in251}", out: "${output.out251}", n: 851, x: 425.500, flag: true}
  - id: stage.kind2
    label: s0852
    if: in252
    options: {path: "${input.in252}", out: "${output.out252}", n: 852, x: 426.000, flag: false}
  - id: stage.kind3
    label: s0853
    options: {path: "${input.in253}", out: "${output.out253}", n: 853, x: 426.500, flag: true}
  - id: stage.kind4
    label: s0854
    options: {path: "${input.in254}", out: "${output.out254}", n: 854, x: 427.000, flag: false}
  - id: stage.kind5
    label: s0855
    unless: in285
    options: {path: "${input.in255}", out: "${output.out255}", n: 855, x: 427.500, flag: true}
  - id: stage.kind6
    label: s0856
    if: in256
    options: {path: "${input.in256}", out: "${output.out256}", n: 856, x: 428.000, flag: false}
  - id: stage.kind7
    label: s0857
    options: {path: "${input.in257}", out: "${output.out257}", n: 857, x: 428.500, flag: true}
  - id: stage.kind8
    label: s0858
    options: {path: "${input.in258}", out: "${output.out258}", n: 858, x: 429.000, flag: false}
  - id: stage.kind9
    label: s0859
    options: {path: "${input.in259}", out: "${output.out259}", n: 859, x: 429.500, flag: true}
  - id: stage.kind10
    label: s0860
    if: in260
    unless: in020
    options: {path: "${input.in260}", out: "${output.out260}", n: 860, x: 430.000, flag: false}
  - id: stage.kind11
    label: s0861
    options: {path: "${input.in261}", out: "${output.out261}", n: 861, x: 430.500, flag: true}
  - id: stage.kind12
    label: s0862
    options: {path: "${input.in262}", out: "${output.out262}", n: 862, x: 431.000, flag: false}
  - id: stage.kind13
    label: s0863
    options: {path: "${input.in263}", out: "${output.out263}", n: 863, x: 431.500, flag: true}
  - id: stage.kind14
    label: s0864
    if: in264
    options: {path: "${input.in264}", out: "${output.out264}", n: 864, x: 432.000, flag: false}
  - id: stage.kind15
    label: s0865
    unless: in055
    options: {path: "${input.in265}", out: "${output.out265}", n: 865, x: 432.500, flag: true}
  - id: stage.kind16
    label: s0866
    options: {path: "${input.in266}", out: "${output.out266}", n: 866, x: 433.000, flag: false}
  - id: stage.kind0
    label: s0867
    options: {path: "${input.in267}", out: "${output.out267}", n: 867, x: 433.500, flag: true}
  - id: stage.kind1
    label: s0868
    if: in268
    options: {path: "${input.in268}", out: "${output.out268}", n: 868, x: 434.000, flag: false}
  - id: stage.kind2
    label: s0869
    options: {path: "${input.in269}", out: "${output.out269}", n: 869, x: 434.500, flag: true}
  - id: stage.kind3
    label: s0870
    unless: in090
    options: {path: "${input.in270}", out: "${output.out270}", n: 870, x: 435.000, flag: false}
  - id: stage.kind4
    label: s0871
    options: {path: "${input.in271}", out: "${output.out271}", n: 871, x: 435.500, flag: true}
  - id: stage.kind5
    label: s0872
    if: in272
    options: {path: "${input.in272}", out: "${output.out272}", n: 872, x: 436.000, flag: false}
  - id: stage.kind6
    label: s0873
    options: {path: "${input.in273}", out: "${output.out273}", n: 873, x: 436.500, flag: true}
  - id: stage.kind7
    label: s0874
    options: {path: "${input.in274}", out: "${output.out274}", n: 874, x: 437.000, flag: false}
  - id: stage.kind8
    label: s0875
    unless: in125
    options: {path: "${input.in275}", out: "${output.out275}", n: 875, x: 437.500, flag: true}
  - id: stage.kind9
    label: s0876
    if: in276
    options: {path: "${input.in276}", out: "${output.out276}", n: 876, x: 438.000, flag: false}
  - id: stage.kind10
    label: s0877
    options: {path: "${input.in277}", out: "${output.out277}", n: 877, x: 438.500, flag: true}
  - id: stage.kind11
    label: s0878
    options: {path: "${input.in278}", out: "${output.out278}", n: 878, x: 439.000, flag: false}
  - id: stage.kind12
    label: s0879
    options: {path: "${input.in279}", out: "${output.out279}", n: 879, x: 439.500, flag: true}
  - id: stage.kind13
    label: s0880
    if: in280
    unless: in160
    options: {path: "${input.in280}", out: "${output.out280}", n: 880, x: 440.000, flag: false}
  - id: stage.kind14
    label: s0881
    options: {path: "${input.in281}", out: "${output.out281}", n: 881, x: 440.500, flag: true}
  - id: stage.kind15
    label: s0882
    options: {path: "${input.in282}", out: "${output.out282}", n: 882, x: 441.000, flag: false}
  - id: stage.kind16
    label: s0883
    options: {path: "${input.in283}", out: "${output.out283}", n: 883, x: 441.500, flag: true}
  - id: stage.kind0
    label: s0884
    if: in284
    options: {path: "${input.in284}", out: "${output.out284}", n: 884, x: 442.000, flag: false}
  - id: stage.kind1
    label: s0885
    unless: in195
    options: {path: "${input.in285}", out: "${output.out285}", n: 885, x: 442.500, flag: true}
  - id: stage.kind2
    label: s0886
    options: {path: "${input.in286}", out: "${output.out286}", n: 886, x: 443.000, flag: false}
  - id: stage.kind3
    label: s0887
    options: {path: "${input.in287}", out: "${output.out287}", n: 887, x: 443.500, flag: true}
  - id: stage.kind4
    label: s0888
    if: in288
    options: {path: "${input.in288}", out: "${output.out288}", n: 888, x: 444.000, flag: false}
  - id: stage.kind5
    label: s0889
    options: {path: "${input.in289}", out: "${output.out289}", n: 889, x: 444.500, flag: true}
  - id: stage.kind6
    label: s0890
    unless: in230
    options: {path: "${input.in290}", out: "${output.out290}", n: 890, x: 445.000, flag: false}
  - id: stage.kind7
    label: s0891
    options: {path: "${input.in291}", out: "${output.out291}", n: 891, x: 445.500, flag: true}
  - id: stage.kind8
    label: s0892
    if: in292
    options: {path: "${input.in292}", out: "${output.out292}", n: 892, x: 446.000, flag: false}
  - id: stage.kind9
    label: s0893
    options: {path: "${input.in293}", out: "${output.out293}", n: 893, x: 446.500, flag: true}
  - id: stage.kind10
    label: s0894
    options: {path: "${input.in294}", out: "${output.out294}", n: 894, x: 447.000, flag: false}
  - id: stage.kind11
    label: s0895
    unless: in265
    options: {path: "${input.in295}", out: "${output.out295}", n: 895, x: 447.500, flag: true}
  - id: stage.kind12
    label: s0896
    if: in296
    options: {path: "${input.in296}", out: "${output.out296}", n: 896, x: 448.000, flag: false}
  - id: stage.kind13
    label: s0897
    options: {path: "${input.in297}", out: "${output.out297}", n: 897, x: 448.500, flag: true}
  - id: stage.kind14
    label: s0898
    options: {path: "${input.in298}", out: "${output.out298}", n: 898, x: 449.000, flag: false}
  - id: stage.kind15
    label: s0899
    options: {path: "${input.in299}", out: "${output.out299}", n: 899, x: 449.500, flag: true}
  - id: stage.kind16
    label: s0900
    if: in000
    unless: in000
    options: {path: "${input.in000}", out: "${output.out000}", n: 900, x: 450.000, flag: false}
  - id: stage.kind0
    label: s0901
    options: {path: "${input.in001}", out: "${output.out001}", n: 901, x: 450.500, flag: true}
  - id: stage.kind1
    label: s0902
    options: {path: "${input.in002}", out: "${output.out002}", n: 902, x: 451.000, flag: false}
  - id: stage.kind2
    label: s0903
    options: {path: "${input.in003}", out: "${output.out003}", n: 903, x: 451.500, flag: true}
  - id: stage.kind3
    label: s0904
    if: in004
    options: {path: "${input.in004}", out: "${output.out004}", n: 904, x: 452.000, flag: false}
  - id: stage.kind4
    label: s0905
    unless: in035
    options: {path: "${input.in005}", out: "${output.out005}", n: 905, x: 452.500, flag: true}
  - id: stage.kind5
    label: s0906
    options: {path: "${input.in006}", out: "${output.out006}", n: 906, x: 453.000, flag: false}
  - id: stage.kind6
    label: s0907
    options: {path: "${input.in007}", out: "${output.out007}", n: 907, x: 453.500, flag: true}
  - id: stage.kind7
    label: s0908
    if: in008
    options: {path: "${input.in008}", out: "${output.out008}", n: 908, x: 454.000, flag: false}
  - id: stage.kind8
    label: s0909
    options: {path: "${input.in009}", out: "${output.out009}", n: 909, x: 454.500, flag: true}
  - id: stage.kind9
    label: s0910
    unless: in070
    options: {path: "${input.in010}", out: "${output.out010}", n: 910, x: 455.000, flag: false}
  - id: stage.kind10
    label: s0911
    options: {path: "${input.in011}", out: "${output.out011}", n: 911, x: 455.500, flag: true}
  - id: stage.kind11
    label: s0912
    if: in012
    options: {path: "${input.in012}", out: "${output.out012}", n: 912, x: 456.000, flag: false}
  - id: stage.kind12
    label: s0913
    options: {path: "${input.in013}", out: "${output.out013}", n: 913, x: 456.500, flag: true}
  - id: stage.kind13
    label: s0914
    options: {path: "${input.in014}", out: "${output.out014}", n: 914, x: 457.000, flag: false}
  - id: stage.kind14
    label: s0915
    unless: in105
    options: {path: "${input.in015}", out: "${output.out015}", n: 915, x: 457.500, flag: true}
  - id: stage.kind15
    label: s0916
    if: in016
    options: {path: "${input.in016}", out: "${output.out016}", n: 916, x: 458.000, flag: false}
  - id: stage.kind16
    label: s0917
    options: {path: "${input.in017}", out: "${output.out017}", n: 917, x: 458.500, flag: true}
  - id: stage.kind0
    label: s0918
    options: {path: "${input.in018}", out: "${output.out018}", n: 918, x: 459.000, flag: false}
  - id: stage.kind1
    label: s0919
    options: {path: "${input.in019}", out: "${output.out019}", n: 919, x: 459.500, flag: true}
  - id: stage.kind2
    label: s0920
    if: in020
    unless: in140
    options: {path: "${input.in020}", out: "${output.out020}", n: 920, x: 460.000, flag: false}
  - id: stage.kind3
    label: s0921
    options: {path: "${input.in021}", out: "${output.out021}", n: 921, x: 460.500, flag: true}
  - id: stage.kind4
    label: s0922
    options: {path: "${input.in022}", out: "${output.out022}", n: 922, x: 461.000, flag: false}
  - id: stage.kind5
    label: s0923
    options: {path: "${input.in023}", out: "${output.out023}", n: 923, x: 461.500, flag: true}
  - id: stage.kind6
    label: s0924
    if: in024
    options: {path: "${input.in024}", out: "${output.out024}", n: 924, x: 462.000, flag: false}
  - id: stage.kind7
    label: s0925
    unless: in175
    options: {path: "${input.in025}", out: "${output.out025}", n: 925, x: 462.500, flag: true}
  - id: stage.kind8
    label: s0926
    options: {path: "${input.in026}", out: "${output.out026}", n: 926, x: 463.000, flag: false}
  - id: stage.kind9
    label: s0927
    options: {path: "${input.in027}", out: "${output.out027}", n: 927, x: 463.500, flag: true}
  - id: stage.kind10
    label: s0928
    if: in028
    options: {path: "${input.in028}", out: "${output.out028}", n: 928, x: 464.000, flag: false}
  - id: stage.kind11
    label: s0929
    options: {path: "${input.in029}", out: "${output.out029}", n: 929, x: 464.500, flag: true}
  - id: stage.kind12
    label: s0930
    unless: in210
    options: {path: "${input.in030}", out: "${output.out030}", n: 930, x: 465.000, flag: false}
  - id: stage.kind13
    label: s0931
    options: {path: "${input.in031}", out: "${output.out031}", n: 931, x: 465.500, flag: true}
  - id: stage.kind14
    label: s0932
    if: in032
    options: {path: "${input.in032}", out: "${output.out032}", n: 932, x: 466.000, flag: false}
  - id: stage.kind15
    label: s0933
    options: {path: "${input.in033}", out: "${output.out033}", n: 933, x: 466.500, flag: true}
  - id: stage.kind16
    label: s0934
    options: {path: "${input.in034}", out: "${output.out034}", n: 934, x: 467.000, flag: false}
  - id: stage.kind0
    label: s0935
    unless: in245
    options: {path: "${input.in035}", out: "${output.out035}", n: 935, x: 467.500, flag: true}
  - id: stage.kind1
    label: s0936
    if: in036
    options: {path: "${input.in036}", out: "${output.out036}", n: 936, x: 468.000, flag: false}
  - id: stage.kind2
    label: s0937
    options: {path: "${input.in037}", out: "${output.out037}", n: 937, x: 468.500, flag: true}
  - id: stage.kind3
    label: s0938
    options: {path: "${input.in038}", out: "${output.out038}", n: 938, x: 469.000, flag: false}
  - id: stage.kind4
    label: s0939
    options: {path: "${input.in039}", out: "${output.out039}", n: 939, x: 469.500, flag: true}
  - id: stage.kind5
    label: s0940
    if: in040
    unless: in280
    options: {path: "${input.in040}", out: "${output.out040}", n: 940, x: 470.000, flag: false}
  - id: stage.kind6
    label: s0941
    options: {path: "${input.in041}", out: "${output.out041}", n: 941, x: 470.500, flag: true}
  - id: stage.kind7
    label: s0942
    options: {path: "${input.in042}", out: "${output.out042}", n: 942, x: 471.000, flag: false}
  - id: stage.kind8
    label: s0943
    options: {path: "${input.in043}", out: "${output.out043}", n: 943, x: 471.500, flag: true}
  - id: stage.kind9
    label: s0944
    if: in044
    options: {path: "${input.in044}", out: "${output.out044}", n: 944, x: 472.000, flag: false}
  - id: stage.kind10
    label: s0945
    unless: in015
    options: {path: "${input.in045}", out: "${output.out045}", n: 945, x: 472.500, flag: true}
  - id: stage.kind11
    label: s0946
    options: {path: "${input.in046}", out: "${output.out046}", n: 946, x: 473.000, flag: false}
  - id: stage.kind12
    label: s0947
    options: {path: "${input.in047}", out: "${output.out047}", n: 947, x: 473.500, flag: true}
  - id: stage.kind13
    label: s0948
    if: in048
    options: {path: "${input.in048}", out: "${output.out048}", n: 948, x: 474.000, flag: false}
  - id: stage.kind14
    label: s0949
    options: {path: "${input.in049}", out: "${output.out049}", n: 949, x: 474.500, flag: true}
  - id: stage.kind15
    label: s0950
    unless: in050
    options: {path: "${input.in050}", out: "${output.out050}", n: 950, x: 475.000, flag: false}
  - id: stage.kind16
    label: s0951
    options: {path: "${input.in051}", out: "${output.out051}", n: 951, x: 475.500, flag: true}
  - id: stage.kind0
    label: s0952
    if: in052
    options: {path: "${input.in052}", out: "${output.out052}", n: 952, x: 476.000, flag: false}
  - id: stage.kind1
    label: s0953
    options: {path: "${input.in053}", out: "${output.out053}", n: 953, x: 476.500, flag: true}
  - id: stage.kind2
    label: s0954
    options: {path: "${input.in054}", out: "${output.out054}", n: 954, x: 477.000, flag: false}
  - id: stage.kind3
    label: s0955
    unless: in085
    options: {path: "${input.in055}", out: "${output.out055}", n: 955, x: 477.500, flag: true}
  - id: stage.kind4
    label: s0956
    if: in056
    options: {path: "${input.in056}", out: "${output.out056}", n: 956, x: 478.000, flag: false}
  - id: stage.kind5
    label: s0957
    options: {path: "${input.in057}", out: "${output.out057}", n: 957, x: 478.500, flag: true}
  - id: stage.kind6
    label: s0958
    options: {path: "${input.in058}", out: "${output.out058}", n: 958, x: 479.000, flag: false}
  - id: stage.kind7
    label: s0959
    options: {path: "${input.in059}", out: "${output.out059}", n: 959, x: 479.500, flag: true}
  - id: stage.kind8
    label: s0960
    if: in060
    unless: in120
    options: {path: "${input.in060}", out: "${output.out060}", n: 960, x: 480.000, flag: false}
  - id: stage.kind9
    label: s0961
    options: {path: "${input.in061}", out: "${output.out061}", n: 961, x: 480.500, flag: true}
  - id: stage.kind10
    label: s0962
    options: {path: "${input.in062}", out: "${output.out062}", n: 962, x: 481.000, flag: false}
  - id: stage.kind11
    label: s0963
    options: {path: "${input.in063}", out: "${output.out063}", n: 963, x: 481.500, flag: true}
  - id: stage.kind12
    label: s0964
    if: in064
    options: {path: "${input.in064}", out: "${output.out064}", n: 964, x: 482.000, flag: false}
  - id: stage.kind13
    label: s0965
    unless: in155
    options: {path: "${input.in065}", out: "${output.out065}", n: 965, x: 482.500, flag: true}
  - id: stage.kind14
    label: s0966
    options: {path: "${input.in066}", out: "${output.out066}", n: 966, x: 483.000, flag: false}
  - id: stage.kind15
    label: s0967
    options: {path: "${input.in067}", out: "${output.out067}", n: 967, x: 483.500, flag: true}
  - id: stage.kind16
    label: s0968
    if: in068
    options: {path: "${input.in068}", out: "${output.out068}", n: 968, x: 484.000, flag: false}
  - id: stage.kind0
    label: s0969
    options: {path: "${input.in069}", out: "${output.out069}", n: 969, x: 484.500, flag: true}
  - id: stage.kind1
    label: s0970
    unless: in190
    options: {path: "${input.in070}", out: "${output.out070}", n: 970, x: 485.000, flag: false}
  - id: stage.kind2
    label: s0971
    options: {path: "${input.in071}", out: "${output.out071}", n: 971, x: 485.500, flag: true}
  - id: stage.kind3
    label: s0972
    if: in072
    options: {path: "${input.in072}", out: "${output.out072}", n: 972, x: 486.000, flag: false}
  - id: stage.kind4
    label: s0973
    options: {path: "${input.in073}", out: "${output.out073}", n: 973, x: 486.500, flag: true}
  - id: stage.kind5
    label: s0974
    options: {path: "${input.in074}", out: "${output.out074}", n: 974, x: 487.000, flag: false}
  - id: stage.kind6
    label: s0975
    unless: in225
    options: {path: "${input.in075}", out: "${output.out075}", n: 975, x: 487.500, flag: true}
  - id: stage.kind7
    label: s0976
    if: in076
    options: {path: "${input.in076}", out: "${output.out076}", n: 976, x: 488.000, flag: false}
  - id: stage.kind8
    label: s0977
    options: {path: "${input.in077}", out: "${output.out077}", n: 977, x: 488.500, flag: true}
  - id: stage.kind9
    label: s0978
    options: {path: "${input.in078}", out: "${output.out078}", n: 978, x: 489.000, flag: false}
  - id: stage.kind10
    label: s0979
    options: {path: "${input.in079}", out: "${output.out079}", n: 979, x: 489.500, flag: true}
  - id: stage.kind11
    label: s0980
    if: in080
    unless: in260
    options: {path: "${input.in080}", out: "${output.out080}", n: 980, x: 490.000, flag: false}
  - id: stage.kind12
    label: s0981
    options: {path: "${input.in081}", out: "${output.out081}", n: 981, x: 490.500, flag: true}
  - id: stage.kind13
    label: s0982
    options: {path: "${input.in082}", out: "${output.out082}", n: 982, x: 491.000, flag: false}
  - id: stage.kind14
    label: s0983
    options: {path: "${input.in083}", out: "${output.out083}", n: 983, x: 491.500, flag: true}
  - id: stage.kind15
    label: s0984
    if: in084
    options: {path: "${input.in084}", out: "${output.out084}", n: 984, x: 492.000, flag: false}
  - id: stage.kind16
    label: s0985
    unless: in295
    options: {path: "${input.in085}", out: "${output.out085}", n: 985, x: 492.500, flag: true}
  - id: stage.kind0
    label: s0986
    options: {path: "${input.in086}", out: "${output.out086}", n: 986, x: 493.000, flag: false}
  - id: stage.kind1
    label: s0987
    options: {path: "${input.in087}", out: "${output.out087}", n: 987, x: 493.500, flag: true}
  - id: stage.kind2
    label: s0988
    if: in088
    options: {path: "${input.in088}", out: "${output.out088}", n: 988, x: 494.000, flag: false}
  - id: stage.kind3
    label: s0989
    options: {path: "${input.in089}", out: "${output.out089}", n: 989, x: 494.500, flag: true}
  - id: stage.kind4
    label: s0990
    unless: in030
    options: {path: "${input.in090}", out: "${output.out090}", n: 990, x: 495.000, flag: false}
  - id: stage.kind5
    label: s0991
    options: {path: "${input.in091}", out: "${output.out091}", n: 991, x: 495.500, flag: true}
  - id: stage.kind6
    label: s0992
    if: in092
    options: {path: "${input.in092}", out: "${output.out092}", n: 992, x: 496.000, flag: false}
  - id: stage.kind7
    label: s0993
    options: {path: "${input.in093}", out: "${output.out093}", n: 993, x: 496.500, flag: true}
  - id: stage.kind8
    label: s0994
    options: {path: "${input.in094}", out: "${output.out094}", n: 994, x: 497.000, flag: false}
  - id: stage.kind9
    label: s0995
    unless: in065
    options: {path: "${input.in095}", out: "${output.out095}", n: 995, x: 497.500, flag: true}
  - id: stage.kind10
    label: s0996
    if: in096
    options: {path: "${input.in096}", out: "${output.out096}", n: 996, x: 498.000, flag: false}
  - id: stage.kind11
    label: s0997
    options: {path: "${input.in097}", out: "${output.out097}", n: 997, x: 498.500, flag: true}
  - id: stage.kind12
    label: s0998
    options: {path: "${input.in098}", out: "${output.out098}", n: 998, x: 499.000, flag: false}
  - id: stage.kind13
    label: s0999
    options: {path: "${input.in099}", out: "${output.out099}", n: 999, x: 499.500, flag: true}
  - id: stage.kind14
    label: s1000
    if: in100
    unless: in100
    options: {path: "${input.in100}", out: "${output.out100}", n: 1000, x: 500.000, flag: false}
  - id: stage.kind15
    label: s1001
    options: {path: "${input.in101}", out: "${output.out101}", n: 1001, x: 500.500, flag: true}
  - id: stage.kind16
    label: s1002
    options: {path: "${input.in102}", out: "${output.out102}", n: 1002, x: 501.000, flag: false}
  - id: stage.kind0
    label: s1003
    options: {path: "${input.in103}", out: "${output.out103}", n: 1003, x: 501.500, flag: true}
  - id: stage.kind1
    label: s1004
    if: in104
    options: {path: "${input.in104}", out: "${output.out104}", n: 1004, x: 502.000, flag: false}
  - id: stage.kind2
    label: s1005
    unless: in135
    options: {path: "${input.in105}", out: "${output.out105}", n: 1005, x: 502.500, flag: true}
  - id: stage.kind3
    label: s1006
    options: {path: "${input.in106}", out: "${output.out106}", n: 1006, x: 503.000, flag: false}
  - id: stage.kind4
    label: s1007
    options: {path: "${input.in107}", out: "${output.out107}", n: 1007, x: 503.500, flag: true}
  - id: stage.kind5
    label: s1008
    if: in108
    options: {path: "${input.in108}", out: "${output.out108}", n: 1008, x: 504.000, flag: false}
  - id: stage.kind6
    label: s1009
    options: {path: "${input.in109}", out: "${output.out109}", n: 1009, x: 504.500, flag: true}
  - id: stage.kind7
    label: s1010
    unless: in170
    options: {path: "${input.in110}", out: "${output.out110}", n: 1010, x: 505.000, flag: false}
  - id: stage.kind8
    label: s1011
    options: {path: "${input.in111}", out: "${output.out111}", n: 1011, x: 505.500, flag: true}
  - id: stage.kind9
    label: s1012
    if: in112
    options: {path: "${input.in112}", out: "${output.out112}", n: 1012, x: 506.000, flag: false}
  - id: stage.kind10
    label: s1013
    options: {path: "${input.in113}", out: "${output.out113}", n: 1013, x: 506.500, flag: true}
  - id: stage.kind11
    label: s1014
    options: {path: "${input.in114}", out: "${output.out114}", n: 1014, x: 507.000, flag: false}
  - id: stage.kind12
    label: s1015
    unless: in205
    options: {path: "${input.in115}", out: "${output.out115}", n: 1015, x: 507.500, flag: true}
  - id: stage.kind13
    label: s1016
    if: in116
    options: {path: "${input.in116}", out: "${output.out116}", n: 1016, x: 508.000, flag: false}
  - id: stage.kind14
    label: s1017
    options: {path: "${input.in117}", out: "${output.out117}", n: 1017, x: 508.500, flag: true}
  - id: stage.kind15
    label: s1018
    options: {path: "${input.in118}", out: "${output.out118}", n: 1018, x: 509.000, flag: false}
  - id: stage.kind16
    label: s1019
    options: {path: "${input.in119}", out: "${output.out119}", n: 1019, x: 509.500, flag: true}
  - id: stage.kind0
    label: s1020
    if: in120
    unless: in240
    options: {path: "${input.in120}", out: "${output.out120}", n: 1020, x: 510.000, flag: false}
  - id: stage.kind1
    label: s1021
    options: {path: "${input.in121}", out: "${output.out121}", n: 1021, x: 510.500, flag: true}
  - id: stage.kind2
    label: s1022
    options: {path: "${input.in122}", out: "${output.out122}", n: 1022, x: 511.000, flag: false}
  - id: stage.kind3
    label: s1023
    options: {path: "${input.in123}", out: "${output.out123}", n: 1023, x: 511.500, flag: true}
  - id: stage.kind4
    label: s1024
    if: in124
    options: {path: "${input.in124}", out: "${output.out124}", n: 1024, x: 512.000, flag: false}
  - id: stage.kind5
    label: s1025
    unless: in275
    options: {path: "${input.in125}", out: "${output.out125}", n: 1025, x: 512.500, flag: true}
  - id: stage.kind6
    label: s1026
    options: {path: "${input.in126}", out: "${output.out126}", n: 1026, x: 513.000, flag: false}
  - id: stage.kind7
    label: s1027
    options: {path: "${input.in127}", out: "${output.out127}", n: 1027, x: 513.500, flag: true}
  - id: stage.kind8
    label: s1028
    if: in128
    options: {path: "${input.in128}", out: "${output.out128}", n: 1028, x: 514.000, flag: false}
  - id: stage.kind9
    label: s1029
    options: {path: "${input.in129}", out: "${output.out129}", n: 1029, x: 514.500, flag: true}
  - id: stage.kind10
    label: s1030
    unless: in010
    options: {path: "${input.in130}", out: "${output.out130}", n: 1030, x: 515.000, flag: false}
  - id: stage.kind11
    label: s1031
    options: {path: "${input.in131}", out: "${output.out131}", n: 1031, x: 515.500, flag: true}
  - id: stage.kind12
    label: s1032
    if: in132
    options: {path: "${input.in132}", out: "${output.out132}", n: 1032, x: 516.000, flag: false}
  - id: stage.kind13
    label: s1033
    options: {path: "${input.in133}", out: "${output.out133}", n: 1033, x: 516.500, flag: true}
  - id: stage.kind14
    label: s1034
    options: {path: "${input.in134}", out: "${output.out134}", n: 1034, x: 517.000, flag: false}
  - id: stage.kind15
    label: s1035
    unless: in045
    options: {path: "${input.in135}", out: "${output.out135}", n: 1035, x: 517.500, flag: true}
  - id: stage.kind16
    label: s1036
    if: in136
    options: {path: "${input.in136}", out: "${output.out136}", n: 1036, x: 518.000, flag: false}
  - id: stage.kind0
    label: s1037
    options: {path: "${input.in137}", out: "${output.out137}", n: 1037, x: 518.500, flag: true}
  - id: stage.kind1
    label: s1038
    options: {path: "${input.in138}", out: "${output.out138}", n: 1038, x: 519.000, flag: false}
  - id: stage.kind2
    label: s1039
    options: {path: "${input.in139}", out: "${output.out139}", n: 1039, x: 519.500, flag: true}
  - id: stage.kind3
    label: s1040
    if: in140
    unless: in080
    options: {path: "${input.in140}", out: "${output.out140}", n: 1040, x: 520.000, flag: false}
  - id: stage.kind4
    label: s1041
    options: {path: "${input.in141}", out: "${output.out141}", n: 1041, x: 520.500, flag: true}
  - id: stage.kind5
    label: s1042
    options: {path: "${input.in142}", out: "${output.out142}", n: 1042, x: 521.000, flag: false}
  - id: stage.kind6
    label: s1043
    options: {path: "${input.in143}", out: "${output.out143}", n: 1043, x: 521.500, flag: true}
  - id: stage.kind7
    label: s1044
    if: in144
    options: {path: "${input.in144}", out: "${output.out144}", n: 1044, x: 522.000, flag: false}
  - id: stage.kind8
    label: s1045
    unless: in115
    options: {path: "${input.in145}", out: "${output.out145}", n: 1045, x: 522.500, flag: true}
  - id: stage.kind9
    label: s1046
    options: {path: "${input.in146}", out: "${output.out146}", n: 1046, x: 523.000, flag: false}
  - id: stage.kind10
    label: s1047
    options: {path: "${input.in147}", out: "${output.out147}", n: 1047, x: 523.500, flag: true}
  - id: stage.kind11
    label: s1048
    if: in148
    options: {path: "${input.in148}", out: "${output.out148}", n: 1048, x: 524.000, flag: false}
  - id: stage.kind12
    label: s1049
    options: {path: "${input.in149}", out: "${output.out149}", n: 1049, x: 524.500, flag: true}
  - id: stage.kind13
    label: s1050
    unless: in150
    options: {path: "${input.in150}", out: "${output.out150}", n: 1050, x: 525.000, flag: false}
  - id: stage.kind14
    label: s1051
    options: {path: "${input.in151}", out: "${output.out151}", n: 1051, x: 525.500, flag: true}
  - id: stage.kind15
    label: s1052
    if: in152
    options: {path: "${input.in152}", out: "${output.out152}", n: 1052, x: 526.000, flag: false}
  - id: stage.kind16
    label: s1053
    options: {path: "${input.in153}", out: "${output.out153}", n: 1053, x: 526.500, flag: true}
  - id: stage.kind0
    label: s1054
    options: {path: "${input.in154}", out: "${output.out154}", n: 1054, x: 527.000, flag: false}
  - id: stage.kind1
    label: s1055
    unless: in185
    options: {path: "${input.in155}", out: "${output.out155}", n: 1055, x: 527.500, flag: true}
  - id: stage.kind2
    label: s1056
    if: in156
    options: {path: "${input.in156}", out: "${output.out156}", n: 1056, x: 528.000, flag: false}
  - id: stage.kind3
    label: s1057
    options: {path: "${input.in157}", out: "${output.out157}", n: 1057, x: 528.500, flag: true}
  - id: stage.kind4
    label: s1058
    options: {path: "${input.in158}", out: "${output.out158}", n: 1058, x: 529.000, flag: false}
  - id: stage.kind5
    label: s1059
    options: {path: "${input.in159}", out: "${output.out159}", n: 1059, x: 529.500, flag: true}
  - id: stage.kind6
    label: s1060
    if: in160
    unless: in220
    options: {path: "${input.in160}", out: "${output.out160}", n: 1060, x: 530.000, flag: false}
  - id: stage.kind7
    label: s1061
    options: {path: "${input.in161}", out: "${output.out161}", n: 1061, x: 530.500, flag: true}
  - id: stage.kind8
    label: s1062
    options: {path: "${input.in162}", out: "${output.out162}", n: 1062, x: 531.000, flag: false}
  - id: stage.kind9
    label: s1063
    options: {path: "${input.in163}", out: "${output.out163}", n: 1063, x: 531.500, flag: true}
  - id: stage.kind10
    label: s1064
    if: in164
    options: {path: "${input.in164}", out: "${output.out164}", n: 1064, x: 532.000, flag: false}
  - id: stage.kind11
    label: s1065
    unless: in255
    options: {path: "${input.in165}", out: "${output.out165}", n: 1065, x: 532.500, flag: true}
  - id: stage.kind12
    label: s1066
    options: {path: "${input.in166}", out: "${output.out166}", n: 1066, x: 533.000, flag: false}
  - id: stage.kind13
    label: s1067
    options: {path: "${input.in167}", out: "${output.out167}", n: 1067, x: 533.500, flag: true}
  - id: stage.kind14
    label: s1068
    if: in168
    options: {path: "${input.in168}", out: "${output.out168}", n: 1068, x: 534.000, flag: false}
  - id: stage.kind15
    label: s1069
    options: {path: "${input.in169}", out: "${output.out169}", n: 1069, x: 534.500, flag: true}
  - id: stage.kind16
    label: s1070
    unless: in290
    options: {path: "${input.in170}", out: "${output.out170}", n: 1070, x: 535.000, flag: false}
  - id: stage.kind0
    label: s1071
    options: {path: "${input.in171}", out: "${output.out171}", n: 1071, x: 535.500, flag: true}
  - id: stage.kind1
    label: s1072
    if: in172
    options: {path: "${input.in172}", out: "${output.out172}", n: 1072, x: 536.000, flag: false}
  - id: stage.kind2
    label: s1073
    options: {path: "${input.in173}", out: "${output.out173}", n: 1073, x: 536.500, flag: true}
  - id: stage.kind3
    label: s1074
    options: {path: "${input.in174}", out: "${output.out174}", n: 1074, x: 537.000, flag: false}
  - id: stage.kind4
    label: s1075
    unless: in025
    options: {path: "${input.in175}", out: "${output.out175}", n: 1075, x: 537.500, flag: true}
  - id: stage.kind5
    label: s1076
    if: in176
    options: {path: "${input.in176}", out: "${output.out176}", n: 1076, x: 538.000, flag: false}
  - id: stage.kind6
    label: s1077
    options: {path: "${input.in177}", out: "${output.out177}", n: 1077, x: 538.500, flag: true}
  - id: stage.kind7
    label: s1078
    options: {path: "${input.in178}", out: "${output.out178}", n: 1078, x: 539.000, flag: false}
  - id: stage.kind8
    label: s1079
    options: {path: "${input.in179}", out: "${output.out179}", n: 1079, x: 539.500, flag: true}
  - id: stage.kind9
    label: s1080
    if: in180
    unless: in060
    options: {path: "${input.in180}", out: "${output.out180}", n: 1080, x: 540.000, flag: false}
  - id: stage.kind10
    label: s1081
    options: {path: "${input.in181}", out: "${output.out181}", n: 1081, x: 540.500, flag: true}
  - id: stage.kind11
    label: s1082
    options: {path: "${input.in182}", out: "${output.out182}", n: 1082, x: 541.000, flag: false}
  - id: stage.kind12
    label: s1083
    options: {path: "${input.in183}", out: "${output.out183}", n: 1083, x: 541.500, flag: true}
  - id: stage.kind13
    label: s1084
    if: in184
    options: {path: "${input.in184}", out: "${output.out184}", n: 1084, x: 542.000, flag: false}
  - id: stage.kind14
    label: s1085
    unless: in095
    options: {path: "${input.in185}", out: "${output.out185}", n: 1085, x: 542.500, flag: true}
  - id: stage.kind15
    label: s1086
    options: {path: "${input.in186}", out: "${output.out186}", n: 1086, x: 543.000, flag: false}
  - id: stage.kind16
    label: s1087
    options: {path: "${input.in187}", out: "${output.out187}", n: 1087, x: 543.500, flag: true}
  - id: stage.kind0
    label: s1088
    if: in188
    options: {path: "${input.in188}", out: "${output.out188}", n: 1088, x: 544.000, flag: false}
  - id: stage.kind1
    label: s1089
    options: {path: "${input.in189}", out: "${output.out189}", n: 1089, x: 544.500, flag: true}
  - id: stage.kind2
    label: s1090
    unless: in130
    options: {path: "${input.in190}", out: "${output.out190}", n: 1090, x: 545.000, flag: false}
  - id: stage.kind3
    label: s1091
    options: {path: "${input.in191}", out: "${output.out191}", n: 1091, x: 545.500, flag: true}
  - id: stage.kind4
    label: s1092
    if: in192
    options: {path: "${input.in192}", out: "${output.out192}", n: 1092, x: 546.000, flag: false}
  - id: stage.kind5
    label: s1093
    options: {path: "${input.in193}", out: "${output.out193}", n: 1093, x: 546.500, flag: true}
  - id: stage.kind6
    label: s1094
    options: {path: "${input.in194}", out: "${output.out194}", n: 1094, x: 547.000, flag: false}
  - id: stage.kind7
    label: s1095
    unless: in165
    options: {path: "${input.in195}", out: "${output.out195}", n: 1095, x: 547.500, flag: true}
  - id: stage.kind8
    label: s1096
    if: in196
    options: {path: "${input.in196}", out: "${output.out196}", n: 1096, x: 548.000, flag: false}
  - id: stage.kind9
    label: s1097
    options: {path: "${input.in197}", out: "${output.out197}", n: 1097, x: 548.500, flag: true}
  - id: stage.kind10
    label: s1098
    options: {path: "${input.in198}", out: "${output.out198}", n: 1098, x: 549.000, flag: false}
  - id: stage.kind11
    label: s1099
    options: {path: "${input.in199}", out: "${output.out199}", n: 1099, x: 549.500, flag: true}
  - id: stage.kind12
    label: s1100
    if: in200
    unless: in200
    options: {path: "${input.in200}", out: "${output.out200}", n: 1100, x: 550.000, flag: false}
  - id: stage.kind13
    label: s1101
    options: {path: "${input.in201}", out: "${output.out201}", n: 1101, x: 550.500, flag: true}
  - id: stage.kind14
    label: s1102
    options: {path: "${input.in202}", out: "${output.out202}", n: 1102, x: 551.000, flag: false}
  - id: stage.kind15
    label: s1103
    options: {path: "${input.in203}", out: "${output.out203}", n: 1103, x: 551.500, flag: true}
  - id: stage.kind16
    label: s1104
    if: in204
    options: {path: "${input.in204}", out: "${output.out204}", n: 1104, x: 552.000, flag: false}
  - id: stage.kind0
    label: s1105
    unless: in235
    options: {path: "${input.in205}", out: "${output.out205}", n: 1105, x: 552.500, flag: true}
  - id: stage.kind1
    label: s1106
    options: {path: "${input.in206}", out: "${output.out206}", n: 1106, x: 553.000, flag: false}
  - id: stage.kind2
    label: s1107
    options: {path: "${input.in207}", out: "${output.out207}", n: 1107, x: 553.500, flag: true}
  - id: stage.kind3
    label: s1108
    if: in208
    options: {path: "${input.in208}", out: "${output.out208}", n: 1108, x: 554.000, flag: false}
  - id: stage.kind4
    label: s1109
    options: {path: "${input.in209}", out: "${output.out209}", n: 1109, x: 554.500, flag: true}
  - id: stage.kind5
    label: s1110
    unless: in270
    options: {path: "${input.in210}", out: "${output.out210}", n: 1110, x: 555.000, flag: false}
  - id: stage.kind6
    label: s1111
    options: {path: "${input.in211}", out: "${output.out211}", n: 1111, x: 555.500, flag: true}
  - id: stage.kind7
    label: s1112
    if: in212
    options: {path: "${input.in212}", out: "${output.out212}", n: 1112, x: 556.000, flag: false}
  - id: stage.kind8
    label: s1113
    options: {path: "${input.in213}", out: "${output.out213}", n: 1113, x: 556.500, flag: true}
  - id: stage.kind9
    label: s1114
    options: {path: "${input.in214}", out: "${output.out214}", n: 1114, x: 557.000, flag: false}
  - id: stage.kind10
    label: s1115
    unless: in005
    options: {path: "${input.in215}", out: "${output.out215}", n: 1115, x: 557.500, flag: true}
  - id: stage.kind11
    label: s1116
    if: in216
    options: {path: "${input.in216}", out: "${output.out216}", n: 1116, x: 558.000, flag: false}
  - id: stage.kind12
    label: s1117
    options: {path: "${input.in217}", out: "${output.out217}", n: 1117, x: 558.500, flag: true}
  - id: stage.kind13
    label: s1118
    options: {path: "${input.in218}", out: "${output.out218}", n: 1118, x: 559.000, flag: false}
  - id: stage.kind14
    label: s1119
    options: {path: "${input.in219}", out: "${output.out219}", n: 1119, x: 559.500, flag: true}
  - id: stage.kind15
    label: s1120
    if: in220
    unless: in040
    options: {path: "${input.in220}", out: "${output.out220}", n: 1120, x: 560.000, flag: false}
  - id: stage.kind16
    label: s1121
    options: {path: "${input.in221}", out: "${output.out221}", n: 1121, x: 560.500, flag: true}
  - id: stage.kind0
    label: s1122
    options: {path: "${input.in222}", out: "${output.out222}", n: 1122, x: 561.000, flag: false}
  - id: stage.kind1
    label: s1123
    options: {path: "${input.in223}", out: "${output.out223}", n: 1123, x: 561.500, flag: true}
  - id: stage.kind2
    label: s1124
    if: in224
    options: {path: "${input.in224}", out: "${output.out224}", n: 1124, x: 562.000, flag: false}
  - id: stage.kind3
    label: s1125
    unless: in075
    options: {path: "${input.in225}", out: "${output.out225}", n: 1125, x: 562.500, flag: true}
  - id: stage.kind4
    label: s1126
    options: {path: "${input.in226}", out: "${output.out226}", n: 1126, x: 563.000, flag: false}
  - id: stage.kind5
    label: s1127
    options: {path: "${input.in227}", out: "${output.out227}", n: 1127, x: 563.500, flag: true}
  - id: stage.kind6
    label: s1128
    if: in228
    options: {path: "${input.in228}", out: "${output.out228}", n: 1128, x: 564.000, flag: false}
  - id: stage.kind7
    label: s1129
    options: {path: "${input.in229}", out: "${output.out229}", n: 1129, x: 564.500, flag: true}
  - id: stage.kind8
    label: s1130
    unless: in110
    options: {path: "${input.in230}", out: "${output.out230}", n: 1130, x: 565.000, flag: false}
  - id: stage.kind9
    label: s1131
    options: {path: "${input.in231}", out: "${output.out231}", n: 1131, x: 565.500, flag: true}
  - id: stage.kind10
    label: s1132
    if: in232
    options: {path: "${input.in232}", out: "${output.out232}", n: 1132, x: 566.000, flag: false}
  - id: stage.kind11
    label: s1133
    options: {path: "${input.in233}", out: "${output.out233}", n: 1133, x: 566.500, flag: true}
  - id: stage.kind12
    label: s1134
    options: {path: "${input.in234}", out: "${output.out234}", n: 1134, x: 567.000, flag: false}
  - id: stage.kind13
    label: s1135
    unless: in145
    options: {path: "${input.in235}", out: "${output.out235}", n: 1135, x: 567.500, flag: true}
  - id: stage.kind14
    label: s1136
    if: in236
    options: {path: "${input.in236}", out: "${output.out236}", n: 1136, x: 568.000, flag: false}
  - id: stage.kind15
    label: s1137
    options: {path: "${input.in237}", out: "${output.out237}", n: 1137, x: 568.500, flag: true}
  - id: stage.kind16
    label: s1138
    options: {path: "${input.in238}", out: "${output.out238}", n: 1138, x: 569.000, flag: false}
  - id: stage.kind0
    label: s1139
    options: {path: "${input.in239}", out: "${output.out239}", n: 1139, x: 569.500, flag: true}
  - id: stage.kind1
    label: s1140
    if: in240
    unless: in180
    options: {path: "${input.in240}", out: "${output.out240}", n: 1140, x: 570.000, flag: false}
  - id: stage.kind2
    label: s1141
    options: {path: "${input.in241}", out: "${output.out241}", n: 1141, x: 570.500, flag: true}
  - id: stage.kind3
    label: s1142
    options: {path: "${input.in242}", out: "${output.out242}", n: 1142, x: 571.000, flag: false}
  - id: stage.kind4
    label: s1143
    options: {path: "${input.in243}", out: "${output.out243}", n: 1143, x: 571.500, flag: true}
  - id: stage.kind5
    label: s1144
    if: in244
    options: {path: "${input.in244}", out: "${output.out244}", n: 1144, x: 572.000, flag: false}
  - id: stage.kind6
    label: s1145
    unless: in215
    options: {path: "${input.in245}", out: "${output.out245}", n: 1145, x: 572.500, flag: true}
  - id: stage.kind7
    label: s1146
    options: {path: "${input.in246}", out: "${output.out246}", n: 1146, x: 573.000, flag: false}
  - id: stage.kind8
    label: s1147
    options: {path: "${input.in247}", out: "${output.out247}", n: 1147, x: 573.500, flag: true}
  - id: stage.kind9
    label: s1148
    if: in248
    options: {path: "${input.in248}", out: "${output.out248}", n: 1148, x: 574.000, flag: false}
  - id: stage.kind10
    label: s1149
    options: {path: "${input.in249}", out: "${output.out249}", n: 1149, x: 574.500, flag: true}
  - id: stage.kind11
    label: s1150
    unless: in250
    options: {path: "${input.in250}", out: "${output.out250}", n: 1150, x: 575.000, flag: false}
  - id: stage.kind12
    label: s1151
    options: {path: "${input.in251}", out: "${output.out251}", n: 1151, x: 575.500, flag: true}
  - id: stage.kind13
    label: s1152
    if: in252
    options: {path: "${input.in252}", out: "${output.out252}", n: 1152, x: 576.000, flag: false}
  - id: stage.kind14
    label: s1153
    options: {path: "${input.in253}", out: "${output.out253}", n: 1153, x: 576.500, flag: true}
  - id: stage.kind15
    label: s1154
    options: {path: "${input.in254}", out: "${output.out254}", n: 1154, x: 577.000, flag: false}
  - id: stage.kind16
    label: s1155
    unless: in285
    options: {path: "${input.in255}", out: "${output.out255}", n: 1155, x: 577.500, flag: true}
  - id: stage.kind0
    label: s1156
    if: in256
    options: {path: "${input.in256}", out: "${output.out256}", n: 1156, x: 578.000, flag: false}
  - id: stage.kind1
    label: s1157
    options: {path: "${input.in257}", out: "${output.out257}", n: 1157, x: 578.500, flag: true}
  - id: stage.kind2
    label: s1158
    options: {path: "${input.in258}", out: "${output.out258}", n: 1158, x: 579.000, flag: false}
  - id: stage.kind3
    label: s1159
    options: {path: "${input.in259}", out: "${output.out259}", n: 1159, x: 579.500, flag: true}
  - id: stage.kind4
    label: s1160
    if: in260
    unless: in020
    options: {path: "${input.in260}", out: "${output.out260}", n: 1160, x: 580.000, flag: false}
  - id: stage.kind5
    label: s1161
    options: {path: "${input.in261}", out: "${output.out261}", n: 1161, x: 580.500, flag: true}
  - id: stage.kind6
    label: s1162
    options: {path: "${input.in262}", out: "${output.out262}", n: 1162, x: 581.000, flag: false}
  - id: stage.kind7
    label: s1163
    options: {path: "${input.in263}", out: "${output.out263}", n: 1163, x: 581.500, flag: true}
  - id: stage.kind8
    label: s1164
    if: in264
    options: {path: "${input.in264}", out: "${output.out264}", n: 1164, x: 582.000, flag: false}
  - id: stage.kind9
    label: s1165
    unless: in055
    options: {path: "${input.in265}", out: "${output.out265}", n: 1165, x: 582.500, flag: true}
  - id: stage.kind10
    label: s1166
    options: {path: "${input.in266}", out: "${output.out266}", n: 1166, x: 583.000, flag: false}
  - id: stage.kind11
    label: s1167
    options: {path: "${input.in267}", out: "${output.out267}", n: 1167, x: 583.500, flag: true}
  - id: stage.kind12
    label: s1168
    if: in268
    options: {path: "${input.in268}", out: "${output.out268}", n: 1168, x: 584.000, flag: false}
  - id: stage.kind13
    label: s1169
    options: {path: "${input.in269}", out: "${output.out269}", n: 1169, x: 584.500, flag: true}
  - id: stage.kind14
    label: s1170
    unless: in090
    options: {path: "${input.in270}", out: "${output.out270}", n: 1170, x: 585.000, flag: false}
  - id: stage.kind15
    label: s1171
    options: {path: "${input.in271}", out: "${output.out271}", n: 1171, x: 585.500, flag: true}
  - id: stage.kind16
    label: s1172
    if: in272
    options: {path: "${input.in272}", out: "${output.out272}", n: 1172, x: 586.000, flag: false}
  - id: stage.kind0
    label: s1173
    options: {path: "${input.in273}", out: "${output.out273}", n: 1173, x: 586.500, flag: true}
  - id: stage.kind1
    label: s1174
    options: {path: "${input.in274}", out: "${output.out274}", n: 1174, x: 587.000, flag: false}
  - id: stage.kind2
    label: s1175
    unless: in125
    options: {path: "${input.in275}", out: "${output.out275}", n: 1175, x: 587.500, flag: true}
  - id: stage.kind3
    label: s1176
    if: in276
    options: {path: "${input.in276}", out: "${output.out276}", n: 1176, x: 588.000, flag: false}
  - id: stage.kind4
    label: s1177
    options: {path: "${input.in277}", out: "${output.out277}", n: 1177, x: 588.500, flag: true}
  - id: stage.kind5
    label: s1178
    options: {path: "${input.in278}", out: "${output.out278}", n: 1178, x: 589.000, flag: false}
  - id: stage.kind6
    label: s1179
    options: {path: "${input.in279}", out: "${output.out279}", n: 1179, x: 589.500, flag: true}
  - id: stage.kind7
    label: s1180
    if: in280
    unless: in160
    options: {path: "${input.in280}", out: "${output.out280}", n: 1180, x: 590.000, flag: false}
  - id: stage.kind8
    label: s1181
    options: {path: "${input.in281}", out: "${output.out281}", n: 1181, x: 590.500, flag: true}
  - id: stage.kind9
    label: s1182
    options: {path: "${input.in282}", out: "${output.out282}", n: 1182, x: 591.000, flag: false}
  - id: stage.kind10
    label: s1183
    options: {path: "${input.in283}", out: "${output.out283}", n: 1183, x: 591.500, flag: true}
  - id: stage.kind11
    label: s1184
    if: in284
    options: {path: "${input.in284}", out: "${output.out284}", n: 1184, x: 592.000, flag: false}
  - id: stage.kind12
    label: s1185
    unless: in195
    options: {path: "${input.in285}", out: "${output.out285}", n: 1185, x: 592.500, flag: true}
  - id: stage.kind13
    label: s1186
    options: {path: "${input.in286}", out: "${output.out286}", n: 1186, x: 593.000, flag: false}
  - id: stage.kind14
    label: s1187
    options: {path: "${input.in287}", out: "${output.out287}", n: 1187, x: 593.500, flag: true}
  - id: stage.kind15
    label: s1188
    if: in288
    options: {path: "${input.in288}", out: "${output.out288}", n: 1188, x: 594.000, flag: false}
  - id: stage.kind16
    label: s1189
    options: {path: "${input.in289}", out: "${output.out289}", n: 1189, x: 594.500, flag: true}
  - id: stage.kind0
    label: s1190
    unless: in230
    options: {path: "${input.in290}", out: "${output.out290}", n: 1190, x: 595.000, flag: false}
  - id: stage.kind1
    label: s1191
    options: {path: "${input.in291}", out: "${output.out291}", n: 1191, x: 595.500, flag: true}
  - id: stage.kind2
    label: s1192
    if: in292
    options: {path: "${input.in292}", out: "${output.out292}", n: 1192, x: 596.000, flag: false}
  - id: stage.kind3
    label: s1193
    options: {path: "${input.in293}", out: "${output.out293}", n: 1193, x: 596.500, flag: true}
  - id: stage.kind4
    label: s1194
    options: {path: "${input.in294}", out: "${output.out294}", n: 1194, x: 597.000, flag: false}
  - id: stage.kind5
    label: s1195
    unless: in265
    options: {path: "${input.in295}", out: "${output.out295}", n: 1195, x: 597.500, flag: true}
  - id: stage.kind6
    label: s1196
    if: in296
    options: {path: "${input.in296}", out: "${output.out296}", n: 1196, x: 598.000, flag: false}
  - id: stage.kind7
    label: s1197
    options: {path: "${input.in297}", out: "${output.out297}", n: 1197, x: 598.500, flag: true}
  - id: stage.kind8
    label: s1198
    options: {path: "${input.in298}", out: "${output.out298}", n: 1198, x: 599.000, flag: false}
  - id: stage.kind9
    label: s1199
    options: {path: "${input.in299}", out: "${output.out299}", n: 1199, x: 599.500, flag: true}
  - id: stage.kind10
    label: s1200
    if: in000
    unless: in000
    options: {path: "${input.in000}", out: "${output.out000}", n: 1200, x: 600.000, flag: false}
  - id: stage.kind11
    label: s1201
    options: {path: "${input.in001}", out: "${output.out001}", n: 1201, x: 600.500, flag: true}
  - id: stage.kind12
    label: s1202
    options: {path: "${input.in002}", out: "${output.out002}", n: 1202, x: 601.000, flag: false}
  - id: stage.kind13
    label: s1203
    options: {path: "${input.in003}", out: "${output.out003}", n: 1203, x: 601.500, flag: true}
  - id: stage.kind14
    label: s1204
    if: in004
    options: {path: "${input.in004}", out: "${output.out004}", n: 1204, x: 602.000, flag: false}
  - id: stage.kind15
    label: s1205
    unless: in035
    options: {path: "${input.in005}", out: "${output.out005}", n: 1205, x: 602.500, flag: true}
  - id: stage.kind16
    label: s1206
    options: {path: "${input.in006}", out: "${output.out006}", n: 1206, x: 603.000, flag: false}
  - id: stage.kind0
    label: s1207
    options: {path: "${input.in007}", out: "${output.out007}", n: 1207, x: 603.500, flag: true}
  - id: stage.kind1
    label: s1208
    if: in008
    options: {path: "${input.in008}", out: "${output.out008}", n: 1208, x: 604.000, flag: false}
  - id: stage.kind2
    label: s1209
    options: {path: "${input.in009}", out: "${output.out009}", n: 1209, x: 604.500, flag: true}
  - id: stage.kind3
    label: s1210
    unless: in070
    options: {path: "${input.in010}", out: "${output.out010}", n: 1210, x: 605.000, flag: false}
  - id: stage.kind4
    label: s1211
    options: {path: "${input.in011}", out: "${output.out011}", n: 1211, x: 605.500, flag: true}
  - id: stage.kind5
    label: s1212
    if: in012
    options: {path: "${input.in012}", out: "${output.out012}", n: 1212, x: 606.000, flag: false}
  - id: stage.kind6
    label: s1213
    options: {path: "${input.in013}", out: "${output.out013}", n: 1213, x: 606.500, flag: true}
  - id: stage.kind7
    label: s1214
    options: {path: "${input.in014}", out: "${output.out014}", n: 1214, x: 607.000, flag: false}
  - id: stage.kind8
    label: s1215
    unless: in105
    options: {path: "${input.in015}", out: "${output.out015}", n: 1215, x: 607.500, flag: true}
  - id: stage.kind9
    label: s1216
    if: in016
    options: {path: "${input.in016}", out: "${output.out016}", n: 1216, x: 608.000, flag: false}
  - id: stage.kind10
    label: s1217
    options: {path: "${input.in017}", out: "${output.out017}", n: 1217, x: 608.500, flag: true}
  - id: stage.kind11
    label: s1218
    options: {path: "${input.in018}", out: "${output.out018}", n: 1218, x: 609.000, flag: false}
  - id: stage.kind12
    label: s1219
    options: {path: "${input.in019}", out: "${output.out019}", n: 1219, x: 609.500, flag: true}
  - id: stage.kind13
    label: s1220
    if: in020
    unless: in140
    options: {path: "${input.in020}", out: "${output.out020}", n: 1220, x: 610.000, flag: false}
  - id: stage.kind14
    label: s1221
    options: {path: "${input.in021}", out: "${output.out021}", n: 1221, x: 610.500, flag: true}
  - id: stage.kind15
    label: s1222
    options: {path: "${input.in022}", out: "${output.out022}", n: 1222, x: 611.000, flag: false}
  - id: stage.kind16
    label: s1223
    options: {path: "${input.in023}", out: "${output.out023}", n: 1223, x: 611.500, flag: true}
  - id: stage.kind0
    label: s1224
    if: in024
    options: {path: "${input.in024}", out: "${output.out024}", n: 1224, x: 612.000, flag: false}
  - id: stage.kind1
    label: s1225
    unless: in175
    options: {path: "${input.in025}", out: "${output.out025}", n: 1225, x: 612.500, flag: true}
  - id: stage.kind2
    label: s1226
    options: {path: "${input.in026}", out: "${output.out026}", n: 1226, x: 613.000, flag: false}
  - id: stage.kind3
    label: s1227
    options: {path: "${input.in027}", out: "${output.out027}", n: 1227, x: 613.500, flag: true}
  - id: stage.kind4
    label: s1228
    if: in028
    options: {path: "${input.in028}", out: "${output.out028}", n: 1228, x: 614.000, flag: false}
  - id: stage.kind5
    label: s1229
    options: {path: "${input.in029}", out: "${output.out029}", n: 1229, x: 614.500, flag: true}
  - id: stage.kind6
    label: s1230
    unless: in210
    options: {path: "${input.in030}", out: "${output.out030}", n: 1230, x: 615.000, flag: false}
  - id: stage.kind7
    label: s1231
    options: {path: "${input.in031}", out: "${output.out031}", n: 1231, x: 615.500, flag: true}
  - id: stage.kind8
    label: s1232
    if: in032
    options: {path: "${input.in032}", out: "${output.out032}", n: 1232, x: 616.000, flag: false}
  - id: stage.kind9
    label: s1233
    options: {path: "${input.in033}", out: "${output.out033}", n: 1233, x: 616.500, flag: true}
  - id: stage.kind10
    label: s1234
    options: {path: "${input.in034}", out: "${output.out034}", n: 1234, x: 617.000, flag: false}
  - id: stage.kind11
    label: s1235
    unless: in245
    options: {path: "${input.in035}", out: "${output.out035}", n: 1235, x: 617.500, flag: true}
  - id: stage.kind12
    label: s1236
    if: in036
    options: {path: "${input.in036}", out: "${output.out036}", n: 1236, x: 618.000, flag: false}
  - id: stage.kind13
    label: s1237
    options: {path: "${input.in037}", out: "${output.out037}", n: 1237, x: 618.500, flag: true}
  - id: stage.kind14
    label: s1238
    options: {path: "${input.in038}", out: "${output.out038}", n: 1238, x: 619.000, flag: false}
  - id: stage.kind15
    label: s1239
    options: {path: "${input.in039}", out: "${output.out039}", n: 1239, x: 619.500, flag: true}
  - id: stage.kind16
    label: s1240
    if: in040
    unless: in280
    options: {path: "${input.in040}", out: "${output.out040}", n: 1240, x: 620.000, flag: false}
  - id: stage.kind0
    label: s1241
    options: {path: "${input.in041}", out: "${output.out041}", n: 1241, x: 620.500, flag: true}
  - id: stage.kind1
    label: s1242
    options: {path: "${input.in042}", out: "${output.out042}", n: 1242, x: 621.000, flag: false}
  - id: stage.kind2
    label: s1243
    options: {path: "${input.in043}", out: "${output.out043}", n: 1243, x: 621.500, flag: true}
  - id: stage.kind3
    label: s1244
    if: in044
    options: {path: "${input.in044}", out: "${output.out044}", n: 1244, x: 622.000, flag: false}
  - id: stage.kind4
    label: s1245
    unless: in015
    options: {path: "${input.in045}", out: "${output.out045}", n: 1245, x: 622.500, flag: true}
  - id: stage.kind5
    label: s1246
    options: {path: "${input.in046}", out: "${output.out046}", n: 1246, x: 623.000, flag: false}
  - id: stage.kind6
    label: s1247
    options: {path: "${input.in047}", out: "${output.out047}", n: 1247, x: 623.500, flag: true}
  - id: stage.kind7
    label: s1248
    if: in048
    options: {path: "${input.in048}", out: "${output.out048}", n: 1248, x: 624.000, flag: false}
  - id: stage.kind8
    label: s1249
    options: {path: "${input.in049}", out: "${output.out049}", n: 1249, x: 624.500, flag: true}
  - id: stage.kind9
    label: s1250
    unless: in050
    options: {path: "${input.in050}", out: "${output.out050}", n: 1250, x: 625.000, flag: false}
  - id: stage.kind10
    label: s1251
    options: {path: "${input.in051}", out: "${output.out051}", n: 1251, x: 625.500, flag: true}
  - id: stage.kind11
    label: s1252
    if: in052
    options: {path: "${input.in052}", out: "${output.out052}", n: 1252, x: 626.000, flag: false}
  - id: stage.kind12
    label: s1253
    options: {path: "${input.in053}", out: "${output.out053}", n: 1253, x: 626.500, flag: true}
  - id: stage.kind13
    label: s1254
    options: {path: "${input.in054}", out: "${output.out054}", n: 1254, x: 627.000, flag: false}
  - id: stage.kind14
    label: s1255
    unless: in085
    options: {path: "${input.in055}", out: "${output.out055}", n: 1255, x: 627.500, flag: true}
  - id: stage.kind15
    label: s1256
    if: in056
    options: {path: "${input.in056}", out: "${output.out056}", n: 1256, x: 628.000, flag: false}
  - id: stage.kind16
    label: s1257
    options: {path: "${input.in057}", out: "${output.out057}", n: 1257, x: 628.500, flag: true}
  - id: stage.kind0
    label: s1258
    options: {path: "${input.in058}", out: "${output.out058}", n: 1258, x: 629.000, flag: false}
  - id: stage.kind1
    label: s1259
    options: {path: "${input.in059}", out: "${output.out059}", n: 1259, x: 629.500, flag: true}
  - id: stage.kind2
    label: s1260
    if: in060
    unless: in120
    options: {path: "${input.in060}", out: "${output.out060}", n: 1260, x: 630.000, flag: false}
  - id: stage.kind3
    label: s1261
    options: {path: "${input.in061}", out: "${output.out061}", n: 1261, x: 630.500, flag: true}
  - id: stage.kind4
    label: s1262
    options: {path: "${input.in062}", out: "${output.out062}", n: 1262, x: 631.000, flag: false}
  - id: stage.kind5
    label: s1263
    options: {path: "${input.in063}", out: "${output.out063}", n: 1263, x: 631.500, flag: true}
  - id: stage.kind6
    label: s1264
    if: in064
    options: {path: "${input.in064}", out: "${output.out064}", n: 1264, x: 632.000, flag: false}
  - id: stage.kind7
    label: s1265
    unless: in155
    options: {path: "${input.in065}", out: "${output.out065}", n: 1265, x: 632.500, flag: true}
  - id: stage.kind8
    label: s1266
    options: {path: "${input.in066}", out: "${output.out066}", n: 1266, x: 633.000, flag: false}
  - id: stage.kind9
    label: s1267
    options: {path: "${input.in067}", out: "${output.out067}", n: 1267, x: 633.500, flag: true}
  - id: stage.kind10
    label: s1268
    if: in068
    options: {path: "${input.in068}", out: "${output.out068}", n: 1268, x: 634.000, flag: false}
  - id: stage.kind11
    label: s1269
    options: {path: "${input.in069}", out: "${output.out069}", n: 1269, x: 634.500, flag: true}
  - id: stage.kind12
    label: s1270
    unless: in190
    options: {path: "${input.in070}", out: "${output.out070}", n: 1270, x: 635.000, flag: false}
  - id: stage.kind13
    label: s1271
    options: {path: "${input.in071}", out: "${output.out071}", n: 1271, x: 635.500, flag: true}
  - id: stage.kind14
    label: s1272
    if: in072
    options: {path: "${input.in072}", out: "${output.out072}", n: 1272, x: 636.000, flag: false}
  - id: stage.kind15
    label: s1273
    options: {path: "${input.in073}", out: "${output.out073}", n: 1273, x: 636.500, flag: true}
  - id: stage.kind16
    label: s1274
    options: {path: "${input.in074}", out: "${output.out074}", n: 1274, x: 637.000, flag: false}
  - id: stage.kind0
    label: s1275
    unless: in225
    options: {path: "${input.in075}", out: "${output.out075}", n: 1275, x: 637.500, flag: true}
  - id: stage.kind1
    label: s1276
    if: in076
    options: {path: "${input.in076}", out: "${output.out076}", n: 1276, x: 638.000, flag: false}
  - id: stage.kind2
    label: s1277
    options: {path: "${input.in077}", out: "${output.out077}", n: 1277, x: 638.500, flag: true}
  - id: stage.kind3
    label: s1278
    options: {path: "${input.in078}", out: "${output.out078}", n: 1278, x: 639.000, flag: false}
  - id: stage.kind4
    label: s1279
    options: {path: "${input.in079}", out: "${output.out079}", n: 1279, x: 639.500, flag: true}
  - id: stage.kind5
    label: s1280
    if: in080
    unless: in260
    options: {path: "${input.in080}", out: "${output.out080}", n: 1280, x: 640.000, flag: false}
  - id: stage.kind6
    label: s1281
    options: {path: "${input.in081}", out: "${output.out081}", n: 1281, x: 640.500, flag: true}
  - id: stage.kind7
    label: s1282
    options: {path: "${input.in082}", out: "${output.out082}", n: 1282, x: 641.000, flag: false}
  - id: stage.kind8
    label: s1283
    options: {path: "${input.in083}", out: "${output.out083}", n: 1283, x: 641.500, flag: true}
  - id: stage.kind9
    label: s1284
    if: in084
    options: {path: "${input.in084}", out: "${output.out084}", n: 1284, x: 642.000, flag: false}
  - id: stage.kind10
    label: s1285
    unless: in295
    options: {path: "${input.in085}", out: "${output.out085}", n: 1285, x: 642.500, flag: true}
  - id: stage.kind11
    label: s1286
    options: {path: "${input.in086}", out: "${output.out086}", n: 1286, x: 643.000, flag: false}
  - id: stage.kind12
    label: s1287
    options: {path: "${input.in087}", out: "${output.out087}", n: 1287, x: 643.500, flag: true}
  - id: stage.kind13
    label: s1288
    if: in088
    options: {path: "${input.in088}", out: "${output.out088}", n: 1288, x: 644.000, flag: false}
  - id: stage.kind14
    label: s1289
    options: {path: "${input.in089}", out: "${output.out089}", n: 1289, x: 644.500, flag: true}
  - id: stage.kind15
    label: s1290
    unless: in030
    options: {path: "${input.in090}", out: "${output.out090}", n: 1290, x: 645.000, flag: false}
  - id: stage.kind16
    label: s1291
    options: {path: "${input.in091}", out: "${output.out091}", n: 1291, x: 645.500, flag: true}
  - id: stage.kind0
    label: s1292
    if: in092
    options: {path: "${input.in092}", out: "${output.out092}", n: 1292, x: 646.000, flag: false}
  - id: stage.kind1
    label: s1293
    options: {path: "${input.in093}", out: "${output.out093}", n: 1293, x: 646.500, flag: true}
  - id: stage.kind2
    label: s1294
    options: {path: "${input.in094}", out: "${output.out094}", n: 1294, x: 647.000, flag: false}
  - id: stage.kind3
    label: s1295
    unless: in065
    options: {path: "${input.in095}", out: "${output.out095}", n: 1295, x: 647.500, flag: true}
  - id: stage.kind4
    label: s1296
    if: in096
    options: {path: "${input.in096}", out: "${output.out096}", n: 1296, x: 648.000, flag: false}
  - id: stage.kind5
    label: s1297
    options: {path: "${input.in097}", out: "${output.out097}", n: 1297, x: 648.500, flag: true}
  - id: stage.kind6
    label: s1298
    options: {path: "${input.in098}", out: "${output.out098}", n: 1298, x: 649.000, flag: false}
  - id: stage.kind7
    label: s1299
    options: {path: "${input.in099}", out: "${output.out099}", n: 1299, x: 649.500, flag: true}
  - id: stage.kind8
    label: s1300
    if: in100
    unless: in100
    options: {path: "${input.in100}", out: "${output.out100}", n: 1300, x: 650.000, flag: false}
  - id: stage.kind9
    label: s1301
    options: {path: "${input.in101}", out: "${output.out101}", n: 1301, x: 650.500, flag: true}
  - id: stage.kind10
    label: s1302
    options: {path: "${input.in102}", out: "${output.out102}", n: 1302, x: 651.000, flag: false}
  - id: stage.kind11
    label: s1303
    options: {path: "${input.in103}", out: "${output.out103}", n: 1303, x: 651.500, flag: true}
  - id: stage.kind12
    label: s1304
    if: in104
    options: {path: "${input.in104}", out: "${output.out104}", n: 1304, x: 652.000, flag: false}
  - id: stage.kind13
    label: s1305
    unless: in135
    options: {path: "${input.in105}", out: "${output.out105}", n: 1305, x: 652.500, flag: true}
  - id: stage.kind14
    label: s1306
    options: {path: "${input.in106}", out: "${output.out106}", n: 1306, x: 653.000, flag: false}
  - id: stage.kind15
    label: s1307
    options: {path: "${input.in107}", out: "${output.out107}", n: 1307, x: 653.500, flag: true}
  - id: stage.kind16
    label: s1308
    if: in108
    options: {path: "${input.in108}", out: "${output.out108}", n: 1308, x: 654.000, flag: false}
  - id: stage.kind0
    label: s1309
    options: {path: "${input.in109}", out: "${output.out109}", n: 1309, x: 654.500, flag: true}
  - id: stage.kind1
    label: s1310
    unless: in170
    options: {path: "${input.in110}", out: "${output.out110}", n: 1310, x: 655.000, flag: false}
  - id: stage.kind2
    label: s1311
    options: {path: "${input.in111}", out: "${output.out111}", n: 1311, x: 655.500, flag: true}
  - id: stage.kind3
    label: s1312
    if: in112
    options: {path: "${input.in112}", out: "${output.out112}", n: 1312, x: 656.000, flag: false}
  - id: stage.kind4
    label: s1313
    options: {path: "${input.in113}", out: "${output.out113}", n: 1313, x: 656.500, flag: true}
  - id: stage.kind5
    label: s1314
    options: {path: "${input.in114}", out: "${output.out114}", n: 1314, x: 657.000, flag: false}
  - id: stage.kind6
    label: s1315
    unless: in205
    options: {path: "${input.in115}", out: "${output.out115}", n: 1315, x: 657.500, flag: true}
  - id: stage.kind7
    label: s1316
    if: in116
    options: {path: "${input.in116}", out: "${output.out116}", n: 1316, x: 658.000, flag: false}
  - id: stage.kind8
    label: s1317
    options: {path: "${input.in117}", out: "${output.out117}", n: 1317, x: 658.500, flag: true}
  - id: stage.kind9
    label: s1318
    options: {path: "${input.in118}", out: "${output.out118}", n: 1318, x: 659.000, flag: false}
  - id: stage.kind10
    label: s1319
    options: {path: "${input.in119}", out: "${output.out119}", n: 1319, x: 659.500, flag: true}
  - id: stage.kind11
    label: s1320
    if: in120
    unless: in240
    options: {path: "${input.in120}", out: "${output.out120}", n: 1320, x: 660.000, flag: false}
  - id: stage.kind12
    label: s1321
    options: {path: "${input.in121}", out: "${output.out121}", n: 1321, x: 660.500, flag: true}
  - id: stage.kind13
    label: s1322
    options: {path: "${input.in122}", out: "${output.out122}", n: 1322, x: 661.000, flag: false}
  - id: stage.kind14
    label: s1323
    options: {path: "${input.in123}", out: "${output.out123}", n: 1323, x: 661.500, flag: true}
  - id: stage.kind15
    label: s1324
    if: in124
    options: {path: "${input.in124}", out: "${output.out124}", n: 1324, x: 662.000, flag: false}
  - id: stage.kind16
    label: s1325
    unless: in275
    options: {path: "${input.in125}", out: "${output.out125}", n: 1325, x: 662.500, flag: true}
  - id: stage.kind0
    label: s1326
    options: {path: "${input.in126}", out: "${output.out126}", n: 1326, x: 663.000, flag: false}
  - id: stage.kind1
    label: s1327
    options: {path: "${input.in127}", out: "${output.out127}", n: 1327, x: 663.500, flag: true}
  - id: stage.kind2
    label: s1328
    if: in128
    options: {path: "${input.in128}", out: "${output.out128}", n: 1328, x: 664.000, flag: false}
  - id: stage.kind3
    label: s1329
    options: {path: "${input.in129}", out: "${output.out129}", n: 1329, x: 664.500, flag: true}
  - id: stage.kind4
    label: s1330
    unless: in010
    options: {path: "${input.in130}", out: "${output.out130}", n: 1330, x: 665.000, flag: false}
  - id: stage.kind5
    label: s1331
    options: {path: "${input.in131}", out: "${output.out131}", n: 1331, x: 665.500, flag: true}
  - id: stage.kind6
    label: s1332
    if: in132
    options: {path: "${input.in132}", out: "${output.out132}", n: 1332, x: 666.000, flag: false}
  - id: stage.kind7
    label: s1333
    options: {path: "${input.in133}", out: "${output.out133}", n: 1333, x: 666.500, flag: true}
  - id: stage.kind8
    label: s1334
    options: {path: "${input.in134}", out: "${output.out134}", n: 1334, x: 667.000, flag: false}
  - id: stage.kind9
    label: s1335
    unless: in045
    options: {path: "${input.in135}", out: "${output.out135}", n: 1335, x: 667.500, flag: true}
  - id: stage.kind10
    label: s1336
    if: in136
    options: {path: "${input.in136}", out: "${output.out136}", n: 1336, x: 668.000, flag: false}
  - id: stage.kind11
    label: s1337
    options: {path: "${input.in137}", out: "${output.out137}", n: 1337, x: 668.500, flag: true}
  - id: stage.kind12
    label: s1338
    options: {path: "${input.in138}", out: "${output.out138}", n: 1338, x: 669.000, flag: false}
  - id: stage.kind13
    label: s1339
    options: {path: "${input.in139}", out: "${output.out139}", n: 1339, x: 669.500, flag: true}
  - id: stage.kind14
    label: s1340
    if: in140
    unless: in080
    options: {path: "${input.in140}", out: "${output.out140}", n: 1340, x: 670.000, flag: false}
  - id: stage.kind15
    label: s1341
    options: {path: "${input.in141}", out: "${output.out141}", n: 1341, x: 670.500, flag: true}
  - id: stage.kind16
    label: s1342
    options: {path: "${input.in142}", out: "${output.out142}", n: 1342, x: 671.000, flag: false}
  - id: stage.kind0
    label: s1343
    options: {path: "${input.in143}", out: "${output.out143}", n: 1343, x: 671.500, flag: true}
  - id: stage.kind1
    label: s1344
    if: in144
    options: {path: "${input.in144}", out: "${output.out144}", n: 1344, x: 672.000, flag: false}
  - id: stage.kind2
    label: s1345
    unless: in115
    options: {path: "${input.in145}", out: "${output.out145}", n: 1345, x: 672.500, flag: true}
  - id: stage.kind3
    label: s1346
    options: {path: "${input.in146}", out: "${output.out146}", n: 1346, x: 673.000, flag: false}
  - id: stage.kind4
    label: s1347
    options: {path: "${input.in147}", out: "${output.out147}", n: 1347, x: 673.500, flag: true}
  - id: stage.kind5
    label: s1348
    if: in148
    options: {path: "${input.in148}", out: "${output.out148}", n: 1348, x: 674.000, flag: false}
  - id: stage.kind6
    label: s1349
    options: {path: "${input.in149}", out: "${output.out149}", n: 1349, x: 674.500, flag: true}
  - id: stage.kind7
    label: s1350
    unless: in150
    options: {path: "${input.in150}", out: "${output.out150}", n: 1350, x: 675.000, flag: false}
  - id: stage.kind8
    label: s1351
    options: {path: "${input.in151}", out: "${output.out151}", n: 1351, x: 675.500, flag: true}
  - id: stage.kind9
    label: s1352
    if: in152
    options: {path: "${input.in152}", out: "${output.out152}", n: 1352, x: 676.000, flag: false}
  - id: stage.kind10
    label: s1353
    options: {path: "${input.in153}", out: "${output.out153}", n: 1353, x: 676.500, flag: true}
  - id: stage.kind11
    label: s1354
    options: {path: "${input.in154}", out: "${output.out154}", n: 1354, x: 677.000, flag: false}
  - id: stage.kind12
    label: s1355
    unless: in185
    options: {path: "${input.in155}", out: "${output.out155}", n: 1355, x: 677.500, flag: true}
  - id: stage.kind13
    label: s1356
    if: in156
    options: {path: "${input.in156}", out: "${output.out156}", n: 1356, x: 678.000, flag: false}
  - id: stage.kind14
    label: s1357
    options: {path: "${input.in157}", out: "${output.out157}", n: 1357, x: 678.500, flag: true}
  - id: stage.kind15
    label: s1358
    options: {path: "${input.in158}", out: "${output.out158}", n: 1358, x: 679.000, flag: false}
  - id: stage.kind16
    label: s1359
    options: {path: "${input.in159}", out: "${output.out159}", n: 1359, x: 679.500, flag: true}
  - id: stage.kind0
    label: s1360
    if: in160
    unless: in220
    options: {path: "${input.in160}", out: "${output.out160}", n: 1360, x: 680.000, flag: false}
  - id: stage.kind1
    label: s1361
    options: {path: "${input.in161}", out: "${output.out161}", n: 1361, x: 680.500, flag: true}
  - id: stage.kind2
    label: s1362
    options: {path: "${input.in162}", out: "${output.out162}", n: 1362, x: 681.000, flag: false}
  - id: stage.kind3
    label: s1363
    options: {path: "${input.in163}", out: "${output.out163}", n: 1363, x: 681.500, flag: true}
  - id: stage.kind4
    label: s1364
    if: in164
    options: {path: "${input.in164}", out: "${output.out164}", n: 1364, x: 682.000, flag: false}
  - id: stage.kind5
    label: s1365
    unless: in255
    options: {path: "${input.in165}", out: "${output.out165}", n: 1365, x: 682.500, flag: true}
  - id: stage.kind6
    label: s1366
    options: {path: "${input.in166}", out: "${output.out166}", n: 1366, x: 683.000, flag: false}
  - id: stage.kind7
    label: s1367
    options: {path: "${input.in167}", out: "${output.out167}", n: 1367, x: 683.500, flag: true}
  - id: stage.kind8
    label: s1368
    if: in168
    options: {path: "${input.in168}", out: "${output.out168}", n: 1368, x: 684.000, flag: false}
  - id: stage.kind9
    label: s1369
    options: {path: "${input.in169}", out: "${output.out169}", n: 1369, x: 684.500, flag: true}
  - id: stage.kind10
    label: s1370
    unless: in290
    options: {path: "${input.in170}", out: "${output.out170}", n: 1370, x: 685.000, flag: false}
  - id: stage.kind11
    label: s1371
    options: {path: "${input.in171}", out: "${output.out171}", n: 1371, x: 685.500, flag: true}
  - id: stage.kind12
    label: s1372
    if: in172
    options: {path: "${input.in172}", out: "${output.out172}", n: 1372, x: 686.000, flag: false}
  - id: stage.kind13
    label: s1373
    options: {path: "${input.in173}", out: "${output.out173}", n: 1373, x: 686.500, flag: true}
  - id: stage.kind14
    label: s1374
    options: {path: "${input.in174}", out: "${output.out174}", n: 1374, x: 687.000, flag: false}
  - id: stage.kind15
    label: s1375
    unless: in025
    options: {path: "${input.in175}", out: "${output.out175}", n: 1375, x: 687.500, flag: true}
  - id: stage.kind16
    label: s1376
    if: in176
    options: {path: "${input.in176}", out: "${output.out176}", n: 1376, x: 688.000, flag: false}
  - id: stage.kind0
    label: s1377
    options: {path: "${input.in177}", out: "${output.out177}", n: 1377, x: 688.500, flag: true}
  - id: stage.kind1
    label: s1378
    options: {path: "${input.in178}", out: "${output.out178}", n: 1378, x: 689.000, flag: false}
  - id: stage.kind2
    label: s1379
    options: {path: "${input.in179}", out: "${output.out179}", n: 1379, x: 689.500, flag: true}
  - id: stage.kind3
    label: s1380
    if: in180
    unless: in060
    options: {path: "${input.in180}", out: "${output.out180}", n: 1380, x: 690.000, flag: false}
  - id: stage.kind4
    label: s1381
    options: {path: "${input.in181}", out: "${output.out181}", n: 1381, x: 690.500, flag: true}
  - id: stage.kind5
    label: s1382
    options: {path: "${input.in182}", out: "${output.out182}", n: 1382, x: 691.000, flag: false}
  - id: stage.kind6
    label: s1383
    options: {path: "${input.in183}", out: "${output.out183}", n: 1383, x: 691.500, flag: true}
  - id: stage.kind7
    label: s1384
    if: in184
    options: {path: "${input.in184}", out: "${output.out184}", n: 1384, x: 692.000, flag: false}
  - id: stage.kind8
    label: s1385
    unless: in095
    options: {path: "${input.in185}", out: "${output.out185}", n: 1385, x: 692.500, flag: true}
  - id: stage.kind9
    label: s1386
    options: {path: "${input.in186}", out: "${output.out186}", n: 1386, x: 693.000, flag: false}
  - id: stage.kind10
    label: s1387
    options: {path: "${input.in187}", out: "${output.out187}", n: 1387, x: 693.500, flag: true}
  - id: stage.kind11
    label: s1388
    if: in188
    options: {path: "${input.in188}", out: "${output.out188}", n: 1388, x: 694.000, flag: false}
  - id: stage.kind12
    label: s1389
    options: {path: "${input.in189}", out: "${output.out189}", n: 1389, x: 694.500, flag: true}
  - id: stage.kind13
    label: s1390
    unless: in130
    options: {path: "${input.in190}", out: "${output.out190}", n: 1390, x: 695.000, flag: false}
  - id: stage.kind14
    label: s1391
    options: {path: "${input.in191}", out: "${output.out191}", n: 1391, x: 695.500, flag: true}
  - id: stage.kind15
    label: s1392
    if: in192
    options: {path: "${input.in192}", out: "${output.out192}", n: 1392, x: 696.000, flag: false}
  - id: stage.kind16
    label: s1393
    options: {path: "${input.in193}", out: "${output.out193}", n: 1393, x: 696.500, flag: true}
  - id: stage.kind0
    label: s1394
    options: {path: "${input.in194}", out: "${output.out194}", n: 1394, x: 697.000, flag: false}
  - id: stage.kind1
    label: s1395
    unless: in165
    options: {path: "${input.in195}", out: "${output.out195}", n: 1395, x: 697.500, flag: true}
  - id: stage.kind2
    label: s1396
    if: in196
    options: {path: "${input.in196}", out: "${output.out196}", n: 1396, x: 698.000, flag: false}
  - id: stage.kind3
    label: s1397
    options: {path: "${input.in197}", out: "${output.out197}", n: 1397, x: 698.500, flag: true}
  - id: stage.kind4
    label: s1398
    options: {path: "${input.in198}", out: "${output.out198}", n: 1398, x: 699.000, flag: false}
  - id: stage.kind5
    label: s1399
    options: {path: "${input.in199}", out: "${output.out199}", n: 1399, x: 699.500, flag: true}
