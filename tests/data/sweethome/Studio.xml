<?xml version='1.0'?>
<home version='5500' name='Studio.sh3d' camera='topCamera' wallHeight='250.0' furnitureSortedProperty='NAME'>
  <property name='Author' value='Véronique PUYBARET / Emmanuel PUYBARET'/>
  <property name='Copyright' value='Sweet Home 3D, Copyright (c) 2017 Emmanuel PUYBARET / eTeks info@eteks.com'/>
  <property name='License' value='CC-BY Creative Commons Attribution 3.0 Unported license or GNU General Public License'/>
  <property name='TotalArea' value='272682'/>
  <furnitureVisibleProperty name='NAME'/>
  <furnitureVisibleProperty name='WIDTH'/>
  <furnitureVisibleProperty name='DEPTH'/>
  <furnitureVisibleProperty name='HEIGHT'/>
  <furnitureVisibleProperty name='VISIBLE'/>
  <environment groundColor='00A8A8A8' skyColor='00CCE4FC' lightColor='00D0D0D0' ceillingLightColor='00D0D0D0' photoWidth='400' photoHeight='233' photoAspectRatio='VIEW_3D_RATIO' photoQuality='2' videoWidth='320' videoAspectRatio='RATIO_4_3' videoQuality='0' videoFrameRate='25'/>
  <compass x='-137.8389' y='-28.975006' diameter='100.0' northDirection='2.9146998' longitude='0.040724345' latitude='0.8528843' timeZone='Europe/Paris'/>
  <observerCamera attribute='observerCamera' lens='PINHOLE' x='268.3578' y='444.17062' z='152.75717' yaw='-2.9197562' pitch='0.1793462' fieldOfView='1.5707964' time='1491480000000'/>
  <camera attribute='topCamera' lens='PINHOLE' x='371.32166' y='378.60944' z='947.96436' yaw='-3.141084' pitch='1.3857963' fieldOfView='1.0995575' time='1491480000000'/>
  <observerCamera attribute='storedCamera' name='Entrance' lens='PINHOLE' x='268.3578' y='444.17062' z='152.75717' yaw='-2.9197562' pitch='0.1793462' fieldOfView='1.5707964' time='1491480000000'/>
  <observerCamera attribute='storedCamera' name='Bedroom' lens='PINHOLE' x='703.0733' y='376.37454' z='141.53201' yaw='-4.367793' pitch='0.10420284' fieldOfView='1.0995575' time='1491480000000'/>
  <observerCamera attribute='storedCamera' name='Kitchen' lens='PINHOLE' x='39.134613' y='85.340546' z='135.98453' yaw='-7.5327983' pitch='0.014202765' fieldOfView='1.0995575' time='1491480000000'/>
  <pieceOfFurniture catalogId='eTeks#armchair' name='Armchair' creator='eTeks' model='com/eteks/sweethome3d/io/resources/armchair.obj' icon='com/eteks/sweethome3d/io/resources/armchair.png' x='680.67426' y='49.562492' angle='1.3089969' width='87.0' depth='92.0' height='87.0' modelSize='104093' dropOnTopElevation='0.37356323'>
    <material name='iris' color='FF00376B' shininess='0.0'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#squareTable' name='Table' creator='eTeks' model='com/eteks/sweethome3d/io/resources/squareTable.obj' icon='com/eteks/sweethome3d/io/resources/squareTable.png' x='479.0968' y='28.154205' angle='3.1415162' width='110.0' depth='60.0' height='40.0' modelSize='3045'>
    <material name='flblonde' color='FF8D0700'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='449.5003' y='22.75' elevation='40.0' width='45.268295' depth='39.024395' height='64.0' modelSize='113183' dropOnTopElevation='-0.0121951215'>
    <material name='amber' color='FF680098'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='494.78445' y='17.25' elevation='40.0' width='45.3' depth='39.0' height='73.0' modelSize='113183' dropOnTopElevation='-0.0121951215'>
    <material name='amber' color='FF010101' shininess='0.0'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='474.66577' y='35.75003' elevation='40.0' angle='1.5707964' width='33.0' depth='28.0' height='44.0' modelSize='113183' dropOnTopElevation='-0.0121951215'>
    <material name='amber' color='FF004790' shininess='0.0'/>
  </pieceOfFurniture>
  <doorOrWindow catalogId='eTeks#sliderWindow126x200' name='Slider window' creator='eTeks' model='com/eteks/sweethome3d/io/resources/sliderWindow126x200.obj' icon='com/eteks/sweethome3d/io/resources/sliderWindow126x200.png' x='538.21576' y='120.38' elevation='11.0' width='176.0' depth='32.76075' height='210.0' modelSize='7637' movable='false' dropOnTopElevation='-0.004761905' wallThickness='0.7936508' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true'/>
  <doorOrWindow catalogId='eTeks#fixedWindow85x123' name='Fixed window' creator='eTeks' model='com/eteks/sweethome3d/io/resources/fixedWindow85x123.obj' icon='com/eteks/sweethome3d/io/resources/fixedWindow85x123.png' x='410.5' y='54.024513' elevation='105.0' angle='1.5707964' width='58.0' depth='26.00075' height='116.0' modelSize='2198' movable='false' dropOnTopElevation='-0.0074626864' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true'/>
  <doorOrWindow catalogId='eTeks#door' name='Door' creator='eTeks' model='com/eteks/sweethome3d/io/resources/door.obj' icon='com/eteks/sweethome3d/io/resources/door.png' x='219.50009' y='296.3578' angle='1.5707965' width='92.5' depth='14.500751' height='208.5' modelSize='13950' movable='false' dropOnTopElevation='-0.004796163' wallThickness='0.51724136' wallDistance='0.06896552' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true' boundToWall='false'>
    <sash xAxis='0.05464481' yAxis='0.5862069' width='0.89071035' startAngle='0.0' endAngle='-1.5707964'/>
    <material name='yellowbrt' color='FF6F6F6F'/>
  </doorOrWindow>
  <pieceOfFurniture catalogId='eTeks#shower' name='Shower' creator='eTeks' model='com/eteks/sweethome3d/io/resources/shower.obj' icon='com/eteks/sweethome3d/io/resources/shower.png' x='53.370472' y='409.7227' angle='3.1415927' width='79.0' depth='79.0' height='211.0' modelSize='21504' movable='false' dropOnTopElevation='0.11848341'/>
  <pieceOfFurniture catalogId='eTeks#washbasinWithCabinet' name='Washbasin with cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/washbasinWithCabinet.obj' icon='com/eteks/sweethome3d/io/resources/washbasinWithCabinet.png' x='37.83338' y='295.25' angle='4.712389' width='101.0' depth='52.0' height='97.0' modelSize='62193' movable='false' dropOnTopElevation='0.7762887'/>
  <pieceOfFurniture catalogId='eTeks#toiletUnit' name='Toilet unit' creator='eTeks' model='com/eteks/sweethome3d/io/resources/toiletUnit.obj' icon='com/eteks/sweethome3d/io/resources/toiletUnit.png' x='188.9272' y='408.21472' angle='3.1415577' width='40.0' depth='80.0' height='62.0' modelSize='125874' movable='false' dropOnTopElevation='0.983871'/>
  <light catalogId='eTeks#wallUplight' name='Wall uplight' creator='eTeks' model='com/eteks/sweethome3d/io/resources/wallUplight.obj' icon='com/eteks/sweethome3d/io/resources/wallUplight.png' x='61.383377' y='249.75' elevation='165.0' width='24.0' depth='12.0' height='26.0' modelSize='5211' dropOnTopElevation='-0.03846154' power='0.5'>
    <lightSource x='0.5' y='0.6666667' z='0.7307692' color='00998764' diameter='0.29166666'/>
  </light>
  <pieceOfFurniture catalogId='eTeks#texturableBox' name='Mirror' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableBox/texturableBox.obj' icon='com/eteks/sweethome3d/io/resources/box.png' x='10.883374' y='296.2055' elevation='139.0' angle='4.712389' width='60.0' depth='0.1' height='70.0' color='FFD1D1D1' modelSize='1661'/>
  <pieceOfFurniture catalogId='eTeks#kitchenUpperCabinet' name='Kitchen upper cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.png' x='130.2134' y='434.7187' elevation='128.0' angle='3.141537' width='60.0' depth='29.0' height='86.200005' modelSize='11464'>
    <material name='white' color='FFFCFCFF'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#texturableCylinder' name='Pipe' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableCylinder/texturableCylinder.obj' icon='com/eteks/sweethome3d/io/resources/cylinder.png' x='212.85005' y='443.71384' angle='1.5707964' width='9.0' depth='9.0' height='250.0' modelSize='6600'/>
  <pieceOfFurniture catalogId='eTeks#fridgeFreezer' name='Fridge &amp; Freezer' creator='eTeks' model='com/eteks/sweethome3d/io/resources/fridgeFreezer.obj' icon='com/eteks/sweethome3d/io/resources/fridgeFreezer.png' x='43.83334' y='44.025173' width='60.0' depth='66.0' height='185.0' modelMirrored='true' modelSize='27608'/>
  <pieceOfFurniture catalogId='eTeks#kitchenCabinet' name='Kitchen cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenCabinet.png' x='106.75932' y='42.52761' angle='6.283121' width='60.0' depth='64.0' height='85.0' modelSize='10991' movable='false'>
    <material name='white' color='FF010101' shininess='0.0'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#sink' name='Sink' creator='eTeks' model='com/eteks/sweethome3d/io/resources/sink.obj' icon='com/eteks/sweethome3d/io/resources/sink.png' x='196.55928' y='42.208893' angle='6.283121' width='120.0' depth='64.0' height='105.5' modelMirrored='true' modelSize='41015' movable='false' dropOnTopElevation='0.8283019'>
    <material name='default'/>
    <material name='white' color='FF010101' shininess='0.0'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#cooker' name='Cooker' creator='eTeks' model='com/eteks/sweethome3d/io/resources/cooker.obj' icon='com/eteks/sweethome3d/io/resources/cooker.png' x='289.44925' y='43.007275' angle='6.283121' width='60.0' depth='64.0' height='85.0' modelSize='42356'/>
  <pieceOfFurniture catalogId='eTeks#dishwasher' name='Dishwasher' creator='eTeks' model='com/eteks/sweethome3d/io/resources/dishwasher.obj' icon='com/eteks/sweethome3d/io/resources/dishwasher.png' x='350.34036' y='43.005283' width='60.0' depth='64.0' height='85.0' modelSize='6737'/>
  <pieceOfFurniture catalogId='eTeks#clothesWasher' name='Clothes washer' creator='eTeks' model='com/eteks/sweethome3d/io/resources/clothesWasher.obj' icon='com/eteks/sweethome3d/io/resources/clothesWasher.png' x='41.833374' y='203.75' angle='3.1415927' width='60.0' depth='63.0' height='85.0' modelSize='22273'/>
  <pieceOfFurniture catalogId='eTeks#chair' name='Chair' creator='eTeks' model='com/eteks/sweethome3d/io/resources/chair.obj' icon='com/eteks/sweethome3d/io/resources/chair.png' x='167.1601' y='162.24179' width='40.0' depth='42.0' height='90.0' modelSize='3025' dropOnTopElevation='0.5133333'>
    <material name='amber' color='FF010101' shininess='0.0'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#chair' name='Chair' creator='eTeks' model='com/eteks/sweethome3d/io/resources/chair.obj' icon='com/eteks/sweethome3d/io/resources/chair.png' x='241.83504' y='211.098' angle='1.8325958' width='40.0' depth='42.0' height='90.0' modelSize='3025' dropOnTopElevation='0.5133333'>
    <material name='amber' color='FF010101' shininess='0.0'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#stool' name='Stool' creator='eTeks' model='com/eteks/sweethome3d/io/resources/stool.obj' icon='com/eteks/sweethome3d/io/resources/stool.png' x='375.96265' y='128.20532' angle='1.5707964' width='40.0' depth='40.0' height='46.0' modelSize='19756'>
    <material name='amber' color='FF8D0700' shininess='0.0'/>
    <material name='dkgrey' color='FFFBFBFB'/>
  </pieceOfFurniture>
  <light catalogId='eTeks#spotlight' name='Spotlight' creator='eTeks' model='com/eteks/sweethome3d/io/resources/spotlight.obj' icon='com/eteks/sweethome3d/io/resources/spotlight.png' x='44.73369' y='227.25749' elevation='140.0' angle='4.712389' width='6.8' depth='9.900001' height='13.1' modelSize='8615' dropOnTopElevation='-0.07633588' power='0.5'>
    <lightSource x='0.5' y='0.091185406' z='0.22137405' color='0044371B' diameter='0.65789473'/>
  </light>
  <light catalogId='eTeks#spotlight' name='Spotlight' creator='eTeks' model='com/eteks/sweethome3d/io/resources/spotlight.obj' icon='com/eteks/sweethome3d/io/resources/spotlight.png' x='184.3603' y='220.17' elevation='140.0' angle='2.3561945' width='6.8' depth='9.900001' height='13.1' modelSize='8615' dropOnTopElevation='-0.07633588' power='0.5'>
    <lightSource x='0.5' y='0.091185406' z='0.22137405' color='0044371B' diameter='0.65789473'/>
  </light>
  <light catalogId='eTeks#wallUplight' name='Wall uplight' creator='eTeks' model='com/eteks/sweethome3d/io/resources/wallUplight.obj' icon='com/eteks/sweethome3d/io/resources/wallUplight.png' x='328.66635' y='16.000002' elevation='165.0' angle='1.7484555E-7' width='24.0' depth='12.0' height='26.0' modelSize='5211' dropOnTopElevation='-0.03846154' power='0.5'>
    <lightSource x='0.5' y='0.6666667' z='0.7307692' color='00998764' diameter='0.29166666'/>
    <material name='flltgrey' color='FFFFC2BB'/>
    <material name='white' color='FF8D0700'/>
  </light>
  <doorOrWindow catalogId='eTeks#doubleWindow126x123' name='Double small window' creator='eTeks' model='com/eteks/sweethome3d/io/resources/doubleWindow126x123.obj' icon='com/eteks/sweethome3d/io/resources/doubleWindow126x123.png' x='203.80089' y='1.6800089' elevation='105.0' angle='1.7484555E-7' width='132.0' depth='35.360752' height='116.0' modelSize='13227' movable='false' dropOnTopElevation='-0.0074626864' wallThickness='0.7352941' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true'>
    <sash xAxis='0.015151516' yAxis='0.7352941' width='0.4810606' startAngle='0.0' endAngle='-1.5707964'/>
    <sash xAxis='0.9848485' yAxis='0.7352941' width='0.4810606' startAngle='3.1415927' endAngle='4.712389'/>
  </doorOrWindow>
  <pieceOfFurniture catalogId='eTeks#texturableCylinder' name='Pipe' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableCylinder/texturableCylinder.obj' icon='com/eteks/sweethome3d/io/resources/cylinder.png' x='392.53125' y='13.500962' angle='1.5707964' width='6.0' depth='6.0' height='250.0' modelSize='6600'/>
  <pieceOfFurniture catalogId='eTeks#texturableCylinder' name='Pipe' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableCylinder/texturableCylinder.obj' icon='com/eteks/sweethome3d/io/resources/cylinder.png' x='385.7316' y='13.601234' angle='1.5707964' width='6.0' depth='6.0' height='250.0' modelSize='6600'/>
  <pieceOfFurniture catalogId='eTeks#squareTable' name='Table' creator='eTeks' model='com/eteks/sweethome3d/io/resources/squareTable.obj' icon='com/eteks/sweethome3d/io/resources/squareTable.png' x='150.62553' y='195.25' angle='3.1415927' width='155.0' depth='80.0' height='74.0' modelSize='3045'>
    <material name='flblonde' color='FF8D0700'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#kitchenUpperCabinet' name='Kitchen upper cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.png' x='158.90002' y='216.09999' elevation='152.0' angle='3.1415927' width='60.0' depth='40.3' height='86.200005' modelSize='11464'>
    <material name='white' color='FF060606'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#kitchenUpperCabinet' name='Kitchen upper cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.png' x='100.833374' y='216.09999' elevation='152.0' angle='3.1415927' width='60.0' depth='40.3' height='86.200005' modelMirrored='true' modelSize='11464'>
    <material name='white' color='FF060606'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#kitchenUpperCabinet' name='Kitchen upper cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.png' x='40.833374' y='216.09999' elevation='152.0' angle='3.1415927' width='60.0' depth='40.3' height='86.200005' modelMirrored='true' modelSize='11464'>
    <material name='white' color='FF060606'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#bookcase' name='Bookcase' creator='eTeks' model='com/eteks/sweethome3d/io/resources/bookcase.obj' icon='com/eteks/sweethome3d/io/resources/bookcase.png' x='717.30743' y='397.6601' angle='1.5707964' width='100.0' depth='30.0' height='211.0' color='FF010101' modelSize='3516' dropOnTopElevation='0.4606635'/>
  <pieceOfFurniture catalogId='eTeks#bookcase' name='Bookcase' creator='eTeks' model='com/eteks/sweethome3d/io/resources/bookcase.obj' icon='com/eteks/sweethome3d/io/resources/bookcase.png' x='717.1074' y='297.6601' angle='1.5707964' width='100.0' depth='30.0' height='211.0' color='FF010101' modelSize='3516' dropOnTopElevation='0.4606635'/>
  <pieceOfFurniture catalogId='eTeks#bedsideTable' name='Bedside table' creator='eTeks' model='com/eteks/sweethome3d/io/resources/bedsideTable.obj' icon='com/eteks/sweethome3d/io/resources/bedsideTable.png' x='483.4629' y='430.2093' angle='3.1415577' width='43.0' depth='38.0' height='50.0' color='FF8D0700' modelSize='2243'/>
  <pieceOfFurniture catalogId='eTeks#slidingDoors' name='Sliding doors' creator='eTeks' model='com/eteks/sweethome3d/io/resources/slidingDoors.obj' icon='com/eteks/sweethome3d/io/resources/slidingDoors.png' x='424.12482' y='371.4424' angle='4.712389' width='155.0' depth='8.5' height='250.0' color='FF8D0700' modelSize='6651' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#tvUnit' name='TV unit' creator='eTeks' model='com/eteks/sweethome3d/io/resources/tvUnit.obj' icon='com/eteks/sweethome3d/io/resources/tvUnit.png' x='679.8071' y='156.19284' width='100.0' depth='52.0' height='93.0' modelSize='9569' dropOnTopElevation='0.44731182'>
    <material name='dkgrey' color='FF8D0700' shininess='0.0'/>
    <material name='grey' color='00000000'/>
  </pieceOfFurniture>
  <light catalogId='eTeks#pendantLamp' name='Pendant lamp' creator='eTeks' model='com/eteks/sweethome3d/io/resources/pendantLamp.obj' icon='com/eteks/sweethome3d/io/resources/pendantLamp.png' x='567.73914' y='291.81384' elevation='185.0' width='60.0' depth='60.0' height='65.0' modelSize='15723' dropOnTopElevation='-0.0125' power='0.5'>
    <lightSource x='0.5' y='0.5' z='0.1875' color='00AA9770' diameter='0.16666667'/>
    <material name='white' color='FFFFC2BB' shininess='0.0'/>
  </light>
  <light catalogId='eTeks#workLamp' name='Work lamp' creator='eTeks' model='com/eteks/sweethome3d/io/resources/workLamp.obj' icon='com/eteks/sweethome3d/io/resources/workLamp.png' x='483.8439' y='429.26724' elevation='50.0' angle='3.6651917' width='12.0' depth='29.5' height='49.3' modelSize='26784' dropOnTopElevation='-0.020283977' power='0.5'>
    <lightSource x='0.5' y='0.09830509' z='0.5983773' color='00463E2E' diameter='0.41666666'/>
  </light>
  <pieceOfFurniture catalogId='eTeks#flatTV' name='Flat TV' creator='eTeks' model='com/eteks/sweethome3d/io/resources/flatTV.obj' icon='com/eteks/sweethome3d/io/resources/flatTV.png' x='680.11334' y='150.87529' elevation='42.0' angle='0.2617994' width='80.0' depth='19.800001' height='52.4' modelSize='13041'/>
  <pieceOfFurniture catalogId='eTeks#bed' name='Bed' creator='eTeks' model='com/eteks/sweethome3d/io/resources/bed.obj' icon='com/eteks/sweethome3d/io/resources/bed.png' x='581.0562' y='351.65564' angle='3.1415577' width='144.6' depth='193.1' height='52.8' modelSize='24868'>
    <material name='flgrey' color='FFC7908A'/>
    <material name='flwhite' color='FF868686'/>
    <material name='ltgrey' color='FFC7908A' shininess='0.0'/>
  </pieceOfFurniture>
  <light catalogId='eTeks#wallUplight' name='Wall uplight' creator='eTeks' model='com/eteks/sweethome3d/io/resources/wallUplight.obj' icon='com/eteks/sweethome3d/io/resources/wallUplight.png' x='344.41663' y='327.34973' elevation='165.0' angle='1.5707964' width='24.0' depth='12.0' height='26.0' modelSize='5211' dropOnTopElevation='-0.03846154' power='0.5'>
    <lightSource x='0.5' y='0.6666667' z='0.7307692' color='00998764' diameter='0.29166666'/>
  </light>
  <pieceOfFurniture catalogId='eTeks#electricRadiator' name='Electric radiator' creator='eTeks' model='com/eteks/sweethome3d/io/resources/electricRadiator.obj' icon='com/eteks/sweethome3d/io/resources/electricRadiator.png' x='423.4767' y='135.01181' elevation='20.0' angle='5.9099443E-4' width='37.0' depth='10.0' height='45.0' modelSize='7415' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#electricRadiator' name='Electric radiator' creator='eTeks' model='com/eteks/sweethome3d/io/resources/electricRadiator.obj' icon='com/eteks/sweethome3d/io/resources/electricRadiator.png' x='15.8' y='141.81342' elevation='20.0' angle='4.712389' width='37.0' depth='10.0' height='45.0' modelSize='7415' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#electricRadiator' name='Electric radiator' creator='eTeks' model='com/eteks/sweethome3d/io/resources/electricRadiator.obj' icon='com/eteks/sweethome3d/io/resources/electricRadiator.png' x='164.275' y='247.82428' elevation='20.0' width='37.0' depth='10.0' height='45.0' modelSize='7415' movable='false'/>
  <doorOrWindow catalogId='eTeks#frontDoor' name='Front door' creator='eTeks' model='com/eteks/sweethome3d/io/resources/frontDoor.obj' icon='com/eteks/sweethome3d/io/resources/frontDoor.png' x='288.1514' y='454.97778' angle='3.1415927' width='101.5' depth='20.445194' height='208.5' modelSize='23993' wallThickness='0.7826087' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true'>
    <sash xAxis='0.049261082' yAxis='0.7826087' width='0.9014778' startAngle='0.0' endAngle='-1.5707964'/>
    <material name='yellowbrt' color='FF9E0400'/>
  </doorOrWindow>
  <wall id='wall0' wallAtStart='wall11' wallAtEnd='wall1' xStart='2.8' yStart='-2.9999847' xEnd='410.5' yEnd='-3.0' height='250.0' thickness='26.0' pattern='reversedHatchDown' topColor='FF282828' rightSideColor='FF6F6F6F'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall1' wallAtStart='wall0' wallAtEnd='wall2' xStart='410.5' yStart='-3.0' xEnd='410.5' yEnd='117.0' height='250.0' thickness='26.0' pattern='reversedHatchDown' topColor='FF282828' leftSideColor='FFEEEEEE' rightSideColor='FF6F6F6F'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall2' wallAtStart='wall1' wallAtEnd='wall3' xStart='410.5' yStart='117.0' xEnd='740.0' yEnd='117.0' height='250.0' thickness='26.0' pattern='reversedHatchDown' topColor='FF282828' leftSideColor='FFEEEEEE' rightSideColor='FFC8C8C8'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall3' wallAtStart='wall2' wallAtEnd='wall14' xStart='740.0' yStart='117.0' xEnd='740.0' yEnd='457.2' height='250.0' thickness='16.0' pattern='reversedHatchDown' topColor='FF282828' rightSideColor='FFC8C8C8'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall4' wallAtEnd='wall9' xStart='222.00005' yStart='451.8' xEnd='222.00005' yEnd='240.0' height='250.0' thickness='7.5' pattern='reversedHatchDown' topColor='FF282828' leftSideColor='FF00376B' rightSideColor='FFC8C8C8'>
    <baseboard attribute='leftSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall5' wallAtEnd='wall6' xStart='354.16663' yStart='457.1518' xEnd='354.16663' yEnd='289.8926' height='250.0' thickness='7.5' pattern='reversedHatchDown' topColor='FF282828' leftSideColor='FFFFC2BB' rightSideColor='FFC8C8C8'>
    <baseboard attribute='leftSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall6' wallAtStart='wall5' xStart='354.16663' yStart='289.8926' xEnd='428.16663' yEnd='289.8926' height='250.0' thickness='7.5' pattern='reversedHatchDown' topColor='FF282828' leftSideColor='FF6F6F6F' rightSideColor='FF6F6F6F'>
    <baseboard attribute='leftSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall7' wallAtEnd='wall8' xStart='424.0' yStart='-11.884985' xEnd='740.0' yEnd='-11.884985' height='110.0' thickness='7.5' pattern='hatchDown' rightSideColor='FFFFC2BB'/>
  <wall id='wall8' wallAtStart='wall7' xStart='740.0' yStart='-11.884985' xEnd='740.0' yEnd='104.0' height='110.0' thickness='16.0' pattern='hatchDown' rightSideColor='FFFFC2BB'/>
  <wall id='wall9' wallAtEnd='wall4' xStart='0.83332825' yStart='240.0' xEnd='222.00005' yEnd='240.0' height='250.0' thickness='7.5' pattern='reversedHatchDown' topColor='FF282828' leftSideColor='FF6F6F6F' rightSideColor='FF00376B'>
    <baseboard attribute='leftSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall10' wallAtStart='wall13' wallAtEnd='wall11' xStart='2.8' yStart='457.2' xEnd='2.8' yEnd='240.0' height='250.0' thickness='16.0' pattern='reversedHatchDown' topColor='FF282828' rightSideColor='FF00376B'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall11' wallAtStart='wall10' wallAtEnd='wall0' xStart='2.8' yStart='240.0' xEnd='2.8' yEnd='-2.9999847' height='250.0' thickness='16.0' pattern='reversedHatchDown' topColor='FF282828' rightSideColor='FFFFC2BB'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall12' wallAtStart='wall15' wallAtEnd='wall13' xStart='354.16663' yStart='457.2' xEnd='222.0' yEnd='457.2' height='250.0' thickness='16.0' pattern='reversedHatchDown' topColor='FF282828' rightSideColor='FFC8C8C8'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall13' wallAtStart='wall12' wallAtEnd='wall10' xStart='222.0' yStart='457.2' xEnd='2.8' yEnd='457.2' height='250.0' thickness='16.0' pattern='reversedHatchDown' topColor='FF282828' rightSideColor='FF00376B'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall14' wallAtStart='wall3' wallAtEnd='wall15' xStart='740.0' yStart='457.2' xEnd='417.36664' yEnd='457.2' height='250.0' thickness='16.0' pattern='reversedHatchDown' topColor='FF282828' rightSideColor='FFFFC2BB'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF6F6F6F'/>
  </wall>
  <wall id='wall15' wallAtStart='wall14' wallAtEnd='wall12' xStart='417.36664' yStart='457.2' xEnd='354.16663' yEnd='457.2' height='250.0' thickness='16.0' pattern='reversedHatchDown' topColor='FF282828' rightSideColor='FFC8C8C8'/>
  <room name='Bathroom' nameXOffset='-4.191681' nameYOffset='-28.263245' areaVisible='true' floorColor='FFC8C8C8' ceilingColor='FFFBFBFB'>
    <point x='10.833374' y='244.58835'/>
    <point x='10.833374' y='450.0637'/>
    <point x='218.25005' y='450.05212'/>
    <point x='218.25005' y='344.0628'/>
    <point x='222.02504' y='344.0628'/>
    <point x='222.02504' y='250.32947'/>
    <point x='218.25005' y='250.32947'/>
    <point x='218.25005' y='244.58835'/>
  </room>
  <room name='Hall' nameXOffset='-2.6919556' nameYOffset='-28.693848' areaVisible='true' floorColor='FF6F6F6F' ceilingColor='FFFBFBFB'>
    <point x='225.75005' y='236.25'/>
    <point x='225.75005' y='249.49112'/>
    <point x='221.97505' y='249.49112'/>
    <point x='221.97505' y='343.22446'/>
    <point x='225.75005' y='343.22446'/>
    <point x='225.75005' y='449.21356'/>
    <point x='237.25005' y='449.21356'/>
    <point x='237.25005' y='451.8'/>
    <point x='338.75006' y='452.26706'/>
    <point x='338.75006' y='449.21356'/>
    <point x='350.41663' y='449.21356'/>
    <point x='350.41663' y='286.1426'/>
    <point x='350.41663' y='236.25'/>
  </room>
  <room name='Bedroom' nameXOffset='-19.85138' nameYOffset='-67.4512' areaVisible='true' areaXOffset='78.91229' areaYOffset='-67.19211' floorColor='FF6F6F6F' ceilingColor='FFFBFBFB'>
    <point x='397.49994' y='129.99646'/>
    <point x='731.9074' y='130.19409'/>
    <point x='731.9074' y='449.20038'/>
    <point x='357.91663' y='449.21344'/>
    <point x='357.91663' y='293.6426'/>
    <point x='421.16663' y='293.6426'/>
    <point x='421.16663' y='286.1426'/>
    <point x='350.41663' y='286.1426'/>
    <point x='350.41663' y='129.99646'/>
  </room>
  <room name='Kitchen' nameXOffset='-97.05948' nameYOffset='-0.25909424' areaVisible='true' floorColor='FF6F6F6F' ceilingColor='FFFBFBFB'>
    <point x='397.49994' y='10.000385'/>
    <point x='397.49994' y='129.99646'/>
    <point x='350.41663' y='129.99646'/>
    <point x='350.41663' y='236.25'/>
    <point x='10.833373' y='236.25'/>
    <point x='10.833328' y='10.025236'/>
  </room>
  <room name='Balcony' nameXOffset='1.8850098' nameYOffset='36.65605' areaVisible='true' areaXOffset='2.5133057' areaYOffset='-2.5133057' floorColor='FFFFC2BB' ceilingVisible='false'>
    <point x='732.0' y='-8.134985'/>
    <point x='732.0' y='104.0'/>
    <point x='423.5' y='104.0'/>
    <point x='423.5' y='-8.134985'/>
  </room>
  <dimensionLine xStart='726.2751' yStart='130.13062' xEnd='726.2751' yEnd='449.1306' offset='-38.003357'/>
  <dimensionLine xStart='10.700012' yStart='19.005562' xEnd='397.7' yEnd='19.005562' offset='-52.729088'/>
  <dimensionLine xStart='12.975174' yStart='10.231049' xEnd='12.975174' yEnd='236.23105' offset='35.039337'/>
  <dimensionLine xStart='15.343765' yStart='244.47568' xEnd='15.343765' yEnd='448.47568' offset='37.396423'/>
  <dimensionLine xStart='11.125015' yStart='451.8687' xEnd='218.12502' yEnd='451.8687' offset='30.345337'/>
  <dimensionLine xStart='424.25' yStart='-1.1368713' xEnd='732.25' yEnd='-1.1368713' offset='-32.529877'/>
  <dimensionLine xStart='226.375' yStart='449.40073' xEnd='350.375' yEnd='449.40073' offset='32.215027'/>
  <dimensionLine xStart='357.95' yStart='449.40073' xEnd='731.95' yEnd='449.40073' offset='31.539978'/>
  <label x='352.8322' y='-68.176956' color='FF8D0700'>
    <textStyle fontSize='30.0'/>
    <text>Studio</text>
  </label>
</home>