<?xml version='1.0'?>
<home version='5500' name='1BedroomApartmentWithRoundWall.sh3d' camera='topCamera' wallHeight='250.0' furnitureSortedProperty='NAME'>
  <property name='Author' value='Véronique PUYBARET / Emmanuel PUYBARET'/>
  <property name='Copyright' value='Sweet Home 3D, Copyright (c) 2017 Emmanuel PUYBARET / eTeks info@eteks.com'/>
  <property name='License' value='CC-BY Creative Commons Attribution 3.0 Unported license or GNU General Public License'/>
  <property name='TotalArea' value='509764'/>
  <furnitureVisibleProperty name='NAME'/>
  <furnitureVisibleProperty name='WIDTH'/>
  <furnitureVisibleProperty name='DEPTH'/>
  <furnitureVisibleProperty name='HEIGHT'/>
  <furnitureVisibleProperty name='VISIBLE'/>
  <environment groundColor='FF598700' skyColor='00CCE4FC' lightColor='00D0D0D0' ceillingLightColor='00D0D0D0' photoWidth='400' photoHeight='216' photoAspectRatio='VIEW_3D_RATIO' photoQuality='2' videoWidth='320' videoAspectRatio='RATIO_4_3' videoQuality='0' videoFrameRate='25'/>
  <compass x='-125.818756' y='50.0' diameter='100.0' northDirection='0.0' longitude='0.040724345' latitude='0.8528843' timeZone='Europe/Paris'/>
  <observerCamera attribute='observerCamera' lens='PINHOLE' x='160.2674' y='613.3228' z='167.51031' yaw='-38.8728' pitch='0.04420632' fieldOfView='1.012291' time='1492084800000'/>
  <camera attribute='topCamera' lens='PINHOLE' x='329.28595' y='529.2522' z='1276.0331' yaw='4.714197' pitch='1.5707964' fieldOfView='1.0995575' time='1492084800000'/>
  <observerCamera attribute='storedCamera' name='Living room and kitchen' lens='PINHOLE' x='12.451035' y='635.4953' z='167.51031' yaw='-38.9828' pitch='0.10920632' fieldOfView='1.012291' time='1492084800000'/>
  <observerCamera attribute='storedCamera' name='Bedroom' lens='PINHOLE' x='105.44261' y='295.53268' z='151.06921' yaw='-33.948826' pitch='0.3324532' fieldOfView='1.3962634' time='1492084800000'/>
  <observerCamera attribute='storedCamera' name='Kitchen' lens='PINHOLE' x='95.49057' y='954.2722' z='161.17859' yaw='-40.25775' pitch='0.13420616' fieldOfView='1.012291' time='1492084800000'/>
  <observerCamera attribute='storedCamera' name='Bathroom' lens='PINHOLE' x='464.62787' y='330.3597' z='154.6524' yaw='-36.617825' pitch='0.42420623' fieldOfView='1.012291' time='1492084800000'/>
  <pieceOfFurniture catalogId='eTeks#bed140x190' name='Bed 140x190' creator='eTeks' model='com/eteks/sweethome3d/io/resources/bed140x190.obj' icon='com/eteks/sweethome3d/io/resources/bed140x190.png' x='210.51895' y='114.10002' width='158.0' depth='208.00005' height='70.0' modelSize='11797' dropOnTopElevation='0.6857143'>
    <material name='bone2' color='FFE0E8FF'/>
    <material name='flyellow' color='FF35210B'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#chest' name='Chest' creator='eTeks' model='com/eteks/sweethome3d/io/resources/chest.obj' icon='com/eteks/sweethome3d/io/resources/chest.png' x='380.82596' y='71.81284' angle='1.3089969' width='110.631256' depth='56.518677' height='80.0' color='FF2A1700' modelSize='52301'/>
  <pieceOfFurniture catalogId='eTeks#chair' name='Chair' creator='eTeks' model='com/eteks/sweethome3d/io/resources/chair.obj' icon='com/eteks/sweethome3d/io/resources/chair.png' x='370.76666' y='230.14114' angle='5.474689' width='40.0' depth='42.0' height='90.0' color='FF35210B' modelSize='3025' dropOnTopElevation='0.5133333'/>
  <pieceOfFurniture catalogId='eTeks#bedsideTable' name='Bedside table' creator='eTeks' model='com/eteks/sweethome3d/io/resources/bedsideTable.obj' icon='com/eteks/sweethome3d/io/resources/bedsideTable.png' x='107.66464' y='29.1' angle='1.7484555E-7' width='37.999996' depth='38.000004' height='50.0' color='FF35210B' modelSize='2243'/>
  <pieceOfFurniture catalogId='eTeks#hotWaterRadiator' name='Hot water radiator' creator='eTeks' model='com/eteks/sweethome3d/io/resources/hotWaterRadiator.obj' icon='com/eteks/sweethome3d/io/resources/hotWaterRadiator.png' x='21.400234' y='253.66586' elevation='7.0' angle='4.712389' width='72.0' depth='20.0' height='64.0' modelSize='336022' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='386.99884' y='34.242416' elevation='80.0' angle='3.1416223' width='30.000006' depth='25.900007' height='42.4' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
  <pieceOfFurniture catalogId='eTeks#chair' name='Chair' creator='eTeks' model='com/eteks/sweethome3d/io/resources/chair.obj' icon='com/eteks/sweethome3d/io/resources/chair.png' x='34.100006' y='177.79602' angle='4.712389' width='40.000015' depth='41.999996' height='90.0' modelSize='3025' dropOnTopElevation='0.5133333'>
    <material name='amber' color='FF2A1700'/>
  </pieceOfFurniture>
  <light catalogId='eTeks#workLamp' name='Work lamp' creator='eTeks' model='com/eteks/sweethome3d/io/resources/workLamp.obj' icon='com/eteks/sweethome3d/io/resources/workLamp.png' x='108.631256' y='31.461618' elevation='52.0' angle='5.100687' width='12.0' depth='29.500008' height='49.3' modelSize='26784' dropOnTopElevation='-0.020283977' power='0.5'>
    <lightSource x='0.5' y='0.09830509' z='0.5983773' color='00463E2E' diameter='0.41666666'/>
  </light>
  <pieceOfFurniture catalogId='eTeks#wardrobe' name='Wardrobe' creator='eTeks' model='com/eteks/sweethome3d/io/resources/wardrobe.obj' icon='com/eteks/sweethome3d/io/resources/wardrobe.png' x='39.453293' y='61.745354' angle='4.712389' width='100.00003' depth='54.00001' height='165.0' modelSize='22284'>
    <material name='white' color='FF2A1700' shininess='0.0'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#shower' name='Shower' creator='eTeks' model='com/eteks/sweethome3d/io/resources/shower.obj' icon='com/eteks/sweethome3d/io/resources/shower.png' x='321.80487' y='358.47086' width='79.00014' depth='79.000015' height='211.0' modelSize='21504' movable='false' dropOnTopElevation='0.11848341'>
    <material name='white' color='00000000'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#texturableCylinder' name='Carpet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableCylinder/texturableCylinder.obj' icon='com/eteks/sweethome3d/io/resources/cylinder.png' x='329.0465' y='427.32742' width='122.0005' depth='82.0003' height='0.5' color='FFC88A00' shininess='0.0' modelSize='6600'/>
  <light catalogId='eTeks#pendantLamp' name='Pendant lamp' creator='eTeks' model='com/eteks/sweethome3d/io/resources/pendantLamp.obj' icon='com/eteks/sweethome3d/io/resources/pendantLamp.png' x='323.2852' y='419.73837' elevation='200.0' angle='3.1415927' width='60.00025' depth='60.000168' height='50.0' modelSize='15723' dropOnTopElevation='-0.0125' power='0.5'>
    <lightSource x='0.5' y='0.5' z='0.1875' color='00AA9770' diameter='0.16666667'/>
    <material name='white' color='FF936100'/>
  </light>
  <pieceOfFurniture catalogId='eTeks#bookcase' name='Bookcase' creator='eTeks' model='com/eteks/sweethome3d/io/resources/bookcase.obj' icon='com/eteks/sweethome3d/io/resources/bookcase.png' x='185.8206' y='435.49808' angle='3.1415927' width='76.0' depth='22.0' height='211.0' color='FF00376B' modelSize='3516' dropOnTopElevation='0.4606635'/>
  <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='554.1927' y='916.7049' angle='1.308997' width='58.0' depth='50.0' height='108.0' modelSize='113183' dropOnTopElevation='-0.0121951215'>
    <material name='amber' color='FF953800'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#fridgeFreezer' name='Fridge &amp; Freezer' creator='eTeks' model='com/eteks/sweethome3d/io/resources/fridgeFreezer.obj' icon='com/eteks/sweethome3d/io/resources/fridgeFreezer.png' x='178.11432' y='546.6817' angle='1.7484555E-7' width='60.0' depth='66.0' height='185.0' modelMirrored='true' modelSize='27608'/>
  <pieceOfFurniture catalogId='eTeks#cooker' name='Cooker' creator='eTeks' model='com/eteks/sweethome3d/io/resources/cooker.obj' icon='com/eteks/sweethome3d/io/resources/cooker.png' x='478.59897' y='545.18164' width='60.0' depth='65.0' height='86.0' modelSize='42356'/>
  <pieceOfFurniture catalogId='eTeks#dishwasher' name='Dishwasher' creator='eTeks' model='com/eteks/sweethome3d/io/resources/dishwasher.obj' icon='com/eteks/sweethome3d/io/resources/dishwasher.png' x='418.11432' y='545.18164' width='60.0' depth='65.0' height='85.0' modelSize='6737'/>
  <pieceOfFurniture catalogId='eTeks#sink' name='Sink' creator='eTeks' model='com/eteks/sweethome3d/io/resources/sink.obj' icon='com/eteks/sweethome3d/io/resources/sink.png' x='328.11432' y='544.68164' angle='1.7484555E-7' width='120.0' depth='64.0' height='105.5' modelSize='41015' movable='false' dropOnTopElevation='0.8283019'/>
  <pieceOfFurniture catalogId='eTeks#kitchenCabinet' name='Kitchen cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenCabinet.png' x='238.11432' y='544.68164' angle='1.7484555E-7' width='60.0' depth='64.0' height='85.0' modelSize='10991' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#kitchenCabinet' name='Kitchen cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenCabinet.png' x='527.6455' y='545.18164' width='37.0' depth='65.0' height='85.0' modelSize='10991' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#stool' name='Stool' creator='eTeks' model='com/eteks/sweethome3d/io/resources/stool.obj' icon='com/eteks/sweethome3d/io/resources/stool.png' x='393.1897' y='715.56824' angle='1.7484555E-7' width='32.0' depth='32.0' height='70.0' modelSize='19756'>
    <material name='amber' color='FF0F0F0F'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#stool' name='Stool' creator='eTeks' model='com/eteks/sweethome3d/io/resources/stool.obj' icon='com/eteks/sweethome3d/io/resources/stool.png' x='465.0097' y='715.56824' angle='1.7484555E-7' width='32.0' depth='32.0' height='70.0' modelSize='19756'>
    <material name='amber' color='FF0F0F0F'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#stool' name='Stool' creator='eTeks' model='com/eteks/sweethome3d/io/resources/stool.obj' icon='com/eteks/sweethome3d/io/resources/stool.png' x='536.82947' y='715.56824' angle='1.7484555E-7' width='32.0' depth='32.0' height='70.0' modelSize='19756'>
    <material name='amber' color='FF0F0F0F'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#piano' name='Piano' creator='eTeks' model='com/eteks/sweethome3d/io/resources/piano.obj' icon='com/eteks/sweethome3d/io/resources/piano.png' x='596.9012' y='851.6045' angle='1.308997' width='140.0' depth='43.0' height='82.0' modelSize='16759'>
    <material name='dkgrey' color='FF35210B'/>
  </pieceOfFurniture>
  <doorOrWindow catalogId='eTeks#openDoor' name='Open door' creator='eTeks' model='com/eteks/sweethome3d/io/resources/openDoor.obj' icon='com/eteks/sweethome3d/io/resources/openDoor.png' x='77.15024' y='285.97086' angle='3.1415927' width='91.5' depth='68.00075' height='208.5' modelMirrored='true' modelSize='13917' movable='false' dropOnTopElevation='-0.004796163' wallThickness='0.11029412' wallDistance='0.014705882' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true'>
    <sash xAxis='0.05464481' yAxis='0.125' width='0.89071035' startAngle='0.0' endAngle='-1.5707964'/>
    <material name='yellowbrt' color='FF35210B'/>
  </doorOrWindow>
  <pieceOfFurniture catalogId='eTeks#roundTable' name='Round table' creator='eTeks' model='com/eteks/sweethome3d/io/resources/roundTable.obj' icon='com/eteks/sweethome3d/io/resources/roundTable.png' x='407.57925' y='264.16415' angle='1.2585855' width='93.0' depth='99.0' height='74.0' color='FF35210B' modelSize='8110'/>
  <doorOrWindow catalogId='eTeks#door' name='Door' creator='eTeks' model='com/eteks/sweethome3d/io/resources/door.obj' icon='com/eteks/sweethome3d/io/resources/door.png' x='145.57056' y='376.54807' angle='4.712389' width='91.5' depth='14.500751' height='208.5' modelMirrored='true' modelSize='13950' movable='false' dropOnTopElevation='-0.004796163' wallThickness='0.51724136' wallDistance='0.06896552' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true'>
    <sash xAxis='0.05464481' yAxis='0.5862069' width='0.89071035' startAngle='0.0' endAngle='-1.5707964'/>
  </doorOrWindow>
  <doorOrWindow catalogId='eTeks#doubleHungWindow80x122' name='Double-hung window' creator='eTeks' model='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.obj' icon='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.png' x='426.75992' y='90.59474' elevation='93.0' angle='1.3089969' width='80.0' depth='23.76075' height='128.0' modelSize='3426' movable='false' dropOnTopElevation='-0.0078125' wallThickness='0.9259259' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true' boundToWall='false'/>
  <doorOrWindow catalogId='eTeks#doubleHungWindow80x122' name='Double-hung window' creator='eTeks' model='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.obj' icon='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.png' x='464.85825' y='232.77957' elevation='93.0' angle='1.3089968' width='80.0' depth='23.76075' height='128.0' modelSize='3426' movable='false' dropOnTopElevation='-0.0078125' wallThickness='0.9259259' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true'/>
  <furnitureGroup name='Small plants' x='458.4908' y='233.43788' elevation='94.0' angle='1.3089969' width='65.6846' depth='21.900787' height='22.599998' dropOnTopElevation='-4.2035403'>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='452.60553' y='211.53883' elevation='94.0' angle='0.32180357' width='16.0' depth='13.8' height='22.6' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='464.85117' y='257.10287' elevation='94.0' angle='1.2585853' width='16.0' depth='13.8' height='22.6' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='460.32312' y='242.51291' elevation='94.0' angle='2.3595912' width='16.0' depth='13.8' height='22.6' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='456.9211' y='226.0885' elevation='94.0' angle='2.1636267' width='16.0' depth='13.8' height='22.6' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
  </furnitureGroup>
  <furnitureGroup name='Small plants' x='421.02225' y='95.80906' elevation='94.0' angle='1.3089969' width='81.781906' depth='21.97882' height='22.613335' dropOnTopElevation='-4.2010612'>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='414.10345' y='65.56817' elevation='94.0' angle='4.802331' width='16.0' depth='13.813334' height='22.613335' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='425.263' y='109.2741' elevation='94.0' angle='0.2617994' width='16.0' depth='13.8' height='22.6' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='420.0008' y='82.23006' elevation='94.0' angle='1.3089969' width='16.0' depth='13.8' height='22.6' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='427.94025' y='125.54453' elevation='94.0' angle='4.9741883' width='16.0' depth='13.8' height='22.6' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
  </furnitureGroup>
  <doorOrWindow catalogId='eTeks#doubleHungWindow80x122' name='Double-hung window' creator='eTeks' model='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.obj' icon='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.png' x='509.47083' y='399.27588' elevation='123.0' angle='1.308997' width='61.0' depth='23.76075' height='98.0' modelSize='3426' movable='false' dropOnTopElevation='-0.0078125' wallThickness='0.9259259' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true'/>
  <pieceOfFurniture catalogId='eTeks#toiletUnit' name='Toilet unit' creator='eTeks' model='com/eteks/sweethome3d/io/resources/toiletUnit.obj' icon='com/eteks/sweethome3d/io/resources/toiletUnit.png' x='187.8206' y='475.58163' angle='4.712389' width='40.0' depth='80.0' height='62.0' modelSize='125874' movable='false' dropOnTopElevation='0.983871'/>
  <doorOrWindow catalogId='eTeks#doubleHungWindow80x122' name='Double-hung window' creator='eTeks' model='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.obj' icon='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.png' x='554.5897' y='567.6617' elevation='93.0' angle='1.308997' width='80.0' depth='23.76075' height='128.0' modelSize='3426' movable='false' dropOnTopElevation='-0.0078125' wallThickness='0.9259259' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true' boundToWall='false'/>
  <doorOrWindow catalogId='eTeks#doubleHungWindow80x122' name='Double-hung window' creator='eTeks' model='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.obj' icon='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.png' x='590.9298' y='703.2849' elevation='93.0' angle='1.308997' width='80.0' depth='23.76075' height='128.0' modelSize='3426' movable='false' dropOnTopElevation='-0.0078125' wallThickness='0.9259259' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true'/>
  <pieceOfFurniture catalogId='eTeks#kitchenCabinet' name='Kitchen cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenCabinet.png' x='496.37415' y='468.7051' angle='1.3089969' width='59.5' depth='41.0' height='123.0' modelMirrored='true' color='FF0C3B72' modelSize='10991' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#texturableCylinder' name='Pipe' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableCylinder/texturableCylinder.obj' icon='com/eteks/sweethome3d/io/resources/cylinder.png' x='514.2942' y='501.554' angle='3.1415927' width='5.0' depth='5.0' height='250.0' color='FFC88A00' modelSize='6600'/>
  <pieceOfFurniture catalogId='eTeks#texturableCylinder' name='Pipe' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableCylinder/texturableCylinder.obj' icon='com/eteks/sweethome3d/io/resources/cylinder.png' x='521.6648' y='501.68167' angle='3.1415927' width='5.0' depth='5.0' height='250.0' color='FFC88A00' modelSize='6600'/>
  <pieceOfFurniture catalogId='eTeks#kitchenCabinet' name='Kitchen cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenCabinet.png' x='463.69882' y='347.33856' angle='1.3089969' width='46.0' depth='41.3' height='75.1' color='FF0C3B72' modelSize='10991' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#washbasinWithCabinet' name='Washbasin with cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/washbasinWithCabinet.obj' icon='com/eteks/sweethome3d/io/resources/washbasinWithCabinet.png' x='479.24344' y='404.77234' angle='1.308997' width='73.0' depth='41.0' height='97.0' modelSize='62193' movable='false' dropOnTopElevation='0.7762887'>
    <material name='white' color='FF0C3B72'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='473.30618' y='331.59158' elevation='75.0' angle='1.2585853' width='16.0' depth='13.8' height='22.6' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
  <doorOrWindow catalogId='eTeks#doubleHungWindow80x122' name='Double-hung window' creator='eTeks' model='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.obj' icon='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.png' x='626.9814' y='837.83124' elevation='93.0' angle='1.308997' width='80.0' depth='23.76075' height='128.0' modelSize='3426' movable='false' dropOnTopElevation='-0.0078125' wallThickness='0.9259259' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true'/>
  <pieceOfFurniture catalogId='eTeks#chair' name='Chair' creator='eTeks' model='com/eteks/sweethome3d/io/resources/chair.obj' icon='com/eteks/sweethome3d/io/resources/chair.png' x='568.0751' y='851.7725' angle='4.5630045' width='40.0' depth='42.0' height='90.0' modelSize='3025' dropOnTopElevation='0.5133333'>
    <material name='amber' color='FF070707'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#stool' name='Stool' creator='eTeks' model='com/eteks/sweethome3d/io/resources/stool.obj' icon='com/eteks/sweethome3d/io/resources/stool.png' x='321.3697' y='715.56824' angle='1.7484555E-7' width='32.0' depth='32.0' height='70.0' modelSize='19756'>
    <material name='amber' color='FF0F0F0F'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#texturableCylinder' name='Carpet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableCylinder/texturableCylinder.obj' icon='com/eteks/sweethome3d/io/resources/cylinder.png' x='298.45306' y='895.38495' angle='6.112402' width='248.0' depth='163.0' height='0.5' color='FF97887C' shininess='0.0' modelSize='6600'/>
  <furnitureGroup name='Bar' x='409.04672' y='675.3236' angle='1.5707964' width='61.0' depth='346.0' height='92.0' movable='false'>
    <pieceOfFurniture catalogId='eTeks#texturableBox' name='Box' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableBox/texturableBox.obj' icon='com/eteks/sweethome3d/io/resources/box.png' x='411.04803' y='674.4718' angle='1.5707964' width='48.5' depth='340.0' height='90.0' modelSize='1661'/>
    <pieceOfFurniture catalogId='eTeks#kitchenCabinet' name='Kitchen cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenCabinet.png' x='278.99686' y='670.17975' angle='3.1415927' width='60.0' depth='43.0' height='85.0' modelMirrored='true' modelSize='10991' movable='false'/>
    <pieceOfFurniture catalogId='eTeks#kitchenCabinet' name='Kitchen cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenCabinet.png' x='338.99686' y='670.17975' angle='3.1415927' width='60.0' depth='43.0' height='85.0' modelSize='10991' movable='false'/>
    <pieceOfFurniture catalogId='eTeks#kitchenCabinet' name='Kitchen cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenCabinet.png' x='398.99686' y='670.17975' angle='3.1415927' width='60.0' depth='43.0' height='85.0' modelMirrored='true' modelSize='10991' movable='false'/>
    <pieceOfFurniture catalogId='eTeks#kitchenCabinet' name='Kitchen cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenCabinet.png' x='458.99686' y='670.17975' angle='3.1415927' width='60.0' depth='43.0' height='85.0' modelSize='10991' movable='false'/>
    <pieceOfFurniture catalogId='eTeks#kitchenCabinet' name='Kitchen cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenCabinet.png' x='518.9967' y='670.17975' angle='3.1415927' width='60.0' depth='43.0' height='85.0' modelSize='10991' movable='false'/>
    <pieceOfFurniture catalogId='eTeks#texturableBox' name='Box' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableBox/texturableBox.obj' icon='com/eteks/sweethome3d/io/resources/box.png' x='409.04672' y='675.3236' elevation='90.0' angle='4.712389' width='61.0' depth='346.0' height='2.0' color='FF35210B' modelSize='1661'/>
  </furnitureGroup>
  <light catalogId='eTeks#pendantLamp' name='Pendant lamp' creator='eTeks' model='com/eteks/sweethome3d/io/resources/pendantLamp.obj' icon='com/eteks/sweethome3d/io/resources/pendantLamp.png' x='304.71896' y='676.5901' elevation='150.0' width='30.0' depth='30.0' height='100.0' modelSize='15723' dropOnTopElevation='-0.0125' power='0.5'>
    <lightSource x='0.5' y='0.5' z='0.1875' color='00AA9770' diameter='0.16666667'/>
    <material name='white' color='FFA53500'/>
  </light>
  <pieceOfFurniture catalogId='eTeks#chest' name='Chest' creator='eTeks' model='com/eteks/sweethome3d/io/resources/chest.obj' icon='com/eteks/sweethome3d/io/resources/chest.png' x='327.42822' y='996.45' angle='2.9486911' width='100.0' depth='55.0' height='80.0' modelSize='52301'>
    <material name='amber' color='FF3F2B14'/>
  </pieceOfFurniture>
  <light catalogId='eTeks#floorUplight' name='Floor uplight' creator='eTeks' model='com/eteks/sweethome3d/io/resources/floorUplight.obj' icon='com/eteks/sweethome3d/io/resources/floorUplight.png' x='46.778778' y='1000.4248' angle='3.6711159' width='33.0' depth='33.0' height='181.0' modelSize='19627' dropOnTopElevation='-0.005524862' power='0.5'>
    <lightSource x='0.5' y='0.5' z='1.0' color='00BBAF96' diameter='0.121212125'/>
  </light>
  <pieceOfFurniture catalogId='eTeks#texturableBox' name='Box' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableBox/texturableBox.obj' icon='com/eteks/sweethome3d/io/resources/box.png' x='368.72116' y='513.18164' elevation='85.0' width='320.0' depth='1.0' height='60.0' color='FF3F2B14' shininess='0.5' modelSize='1661'/>
  <furnitureGroup name='Small plants' x='620.4193' y='838.14075' elevation='94.0' angle='4.4505897' width='81.77875' depth='20.738525' height='22.599998' dropOnTopElevation='-4.2035403'>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='627.99005' y='870.1652' elevation='94.0' angle='4.4505897' width='15.993153' depth='13.802336' height='22.6' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='617.4912' y='827.21295' elevation='94.0' angle='3.403391' width='15.985546' depth='13.789396' height='22.586674' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='623.78125' y='849.8594' elevation='94.0' angle='4.4505897' width='15.993153' depth='13.789012' height='22.586674' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='612.7897' y='808.5888' elevation='94.0' angle='1.8325962' width='15.987704' depth='13.787536' height='22.586674' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
  </furnitureGroup>
  <furnitureGroup name='Small plants' x='549.2009' y='569.87994' elevation='94.0' angle='1.308997' width='67.788086' depth='16.062012' height='22.600006' dropOnTopElevation='-4.203539'>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='543.5943' y='544.5762' elevation='94.0' angle='1.308997' width='16.002678' depth='13.794923' height='22.600002' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='555.9887' y='594.5181' elevation='94.0' angle='1.2585858' width='16.002378' depth='13.795046' height='22.600002' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='551.46014' y='578.44257' elevation='94.0' angle='2.8797941' width='15.994114' depth='13.80231' height='22.0' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='548.05707' y='562.8631' elevation='94.0' angle='1.2585858' width='16.002378' depth='13.795046' height='22.600002' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
  </furnitureGroup>
  <furnitureGroup name='Small plants' x='584.3751' y='705.0617' elevation='94.0' angle='1.308997' width='79.34076' depth='21.973267' height='22.600006' dropOnTopElevation='-4.203539'>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='581.0531' y='689.62976' elevation='94.0' angle='1.308997' width='15.99391' depth='13.802726' height='22.600002' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='585.178' y='705.6748' elevation='94.0' angle='0.26179814' width='15.986316' depth='13.790156' height='22.586676' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='576.54205' y='674.3699' elevation='94.0' angle='1.3089972' width='15.99391' depth='13.789401' height='22.586676' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='587.8546' y='720.3674' elevation='94.0' angle='4.9741893' width='15.988585' depth='13.788199' height='22.586676' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='590.9799' y='733.6175' elevation='94.0' angle='4.9741893' width='16.0' depth='13.8' height='22.6' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
  </furnitureGroup>
  <pieceOfFurniture catalogId='eTeks#flatTV' name='Flat TV' creator='eTeks' model='com/eteks/sweethome3d/io/resources/flatTV.obj' icon='com/eteks/sweethome3d/io/resources/flatTV.png' x='328.20563' y='998.5087' elevation='80.0' angle='2.9562304' width='110.0' depth='17.0' height='67.0' modelSize='13041'/>
  <light catalogId='eTeks#pendantLamp' name='Pendant lamp' creator='eTeks' model='com/eteks/sweethome3d/io/resources/pendantLamp.obj' icon='com/eteks/sweethome3d/io/resources/pendantLamp.png' x='499.8815' y='675.3276' elevation='150.0' width='30.0' depth='30.0' height='100.0' modelSize='15723' dropOnTopElevation='-0.0125' power='0.5'>
    <lightSource x='0.5' y='0.5' z='0.1875' color='00AA9770' diameter='0.16666667'/>
    <material name='white' color='FFA53500'/>
  </light>
  <doorOrWindow catalogId='eTeks#doubleHungWindow80x122' name='Double-hung window' creator='eTeks' model='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.obj' icon='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.png' x='125.37613' y='1053.5115' elevation='93.0' angle='0.02473116' width='80.0' depth='21.0' height='128.0' modelSize='3426' movable='false' dropOnTopElevation='-0.0078125' wallThickness='0.9259259' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true' boundToWall='false'/>
  <furnitureGroup name='Small plants' x='126.374146' y='1045.0134' elevation='94.0' angle='3.2078705' width='83.40408' depth='22.123657' height='22.600006' dropOnTopElevation='-4.203539'>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='157.48532' y='1046.4935' elevation='94.0' angle='3.939695' width='15.993902' depth='13.8028' height='22.600002' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='112.216255' y='1044.7671' elevation='94.0' angle='2.1606724' width='15.986386' depth='13.790186' height='22.586676' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='144.10242' y='1045.6074' elevation='94.0' angle='2.6448205' width='15.993823' depth='13.789491' height='22.586676' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='95.166306' y='1042.1082' elevation='94.0' angle='0.58988094' width='15.988627' depth='13.788257' height='22.586676' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='129.92844' y='1045.8347' elevation='94.0' angle='2.5387602' width='15.999937' depth='13.799879' height='22.6' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
  </furnitureGroup>
  <pieceOfFurniture catalogId='eTeks#kitchenUpperCabinet' name='Kitchen upper cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.png' x='418.11432' y='530.18164' elevation='145.0' width='60.0' depth='35.0' height='86.200005' modelMirrored='true' modelSize='11464'/>
  <pieceOfFurniture catalogId='eTeks#kitchenUpperCabinet' name='Kitchen upper cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.png' x='358.11432' y='530.18164' elevation='145.0' width='60.0' depth='35.0' height='86.200005' modelSize='11464'/>
  <pieceOfFurniture catalogId='eTeks#kitchenUpperCabinet' name='Kitchen upper cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.png' x='298.11432' y='530.18164' elevation='145.0' width='60.0' depth='35.0' height='86.200005' modelMirrored='true' modelSize='11464'/>
  <pieceOfFurniture catalogId='eTeks#kitchenUpperCabinet' name='Kitchen upper cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.png' x='238.11432' y='530.18164' elevation='145.0' width='60.0' depth='35.0' height='86.200005' modelSize='11464'/>
  <pieceOfFurniture catalogId='eTeks#kitchenUpperCabinet' name='Kitchen upper cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.png' x='478.61432' y='535.68164' elevation='145.0' width='61.0' depth='46.0' height='59.0' modelSize='11464'/>
  <pieceOfFurniture catalogId='eTeks#texturableCylinder' name='Cylinder' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableCylinder/texturableCylinder.obj' icon='com/eteks/sweethome3d/io/resources/cylinder.png' x='478.25018' y='529.68164' elevation='200.5' width='20.0' depth='20.0' height='50.0' modelSize='6600'/>
  <pieceOfFurniture catalogId='eTeks#texturableCylinder' name='Pipe' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableCylinder/texturableCylinder.obj' icon='com/eteks/sweethome3d/io/resources/cylinder.png' x='525.3441' y='518.87555' angle='1.308997' width='8.0' depth='8.0' height='250.0' modelSize='6600'/>
  <pieceOfFurniture catalogId='eTeks#texturableBox' name='Mirror' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableBox/texturableBox.obj' icon='com/eteks/sweethome3d/io/resources/box.png' x='296.79633' y='505.08167' elevation='26.0' angle='3.1415927' width='55.0' depth='0.2' height='150.0' color='FFC2C2C2' modelSize='1661'/>
  <furnitureGroup name='Small plants' x='527.08685' y='971.53436' elevation='94.0' angle='2.7258368' width='80.83232' depth='22.280518' height='22.599998' dropOnTopElevation='-4.2035403'>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='535.62897' y='968.1466' elevation='94.0' angle='2.0303237' width='15.982553' depth='13.804903' height='22.599997' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='519.7136' y='973.9437' elevation='94.0' angle='1.6786376' width='15.982839' depth='13.782805' height='22.58667' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='554.8099' y='960.2731' elevation='94.0' angle='2.1098979' width='15.98256' depth='13.79157' height='22.58667' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
    <pieceOfFurniture catalogId='eTeks#plant' name='Plant' creator='eTeks' model='com/eteks/sweethome3d/io/resources/plant.obj' icon='com/eteks/sweethome3d/io/resources/plant.png' x='499.212' y='982.8002' elevation='94.0' angle='0.1078431' width='15.98007' depth='13.785197' height='22.58667' modelSize='113183' dropOnTopElevation='-0.0121951215'/>
  </furnitureGroup>
  <doorOrWindow catalogId='eTeks#doubleHungWindow80x122' name='Double-hung window' creator='eTeks' model='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.obj' icon='com/eteks/sweethome3d/io/resources/doubleHungWindow80x122.png' x='531.09973' y='978.3659' elevation='93.0' angle='5.8848825' width='79.999985' depth='21.0' height='128.0' modelSize='3426' movable='false' dropOnTopElevation='-0.0078125' wallThickness='0.9259259' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true' boundToWall='false'/>
  <pieceOfFurniture catalogId='eTeks#hotWaterRadiator' name='Hot water radiator' creator='eTeks' model='com/eteks/sweethome3d/io/resources/hotWaterRadiator.obj' icon='com/eteks/sweethome3d/io/resources/hotWaterRadiator.png' x='22.099997' y='473.29358' elevation='7.0' angle='4.712389' width='72.0' depth='20.0' height='64.0' modelSize='336022' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#hotWaterRadiator' name='Hot water radiator' creator='eTeks' model='com/eteks/sweethome3d/io/resources/hotWaterRadiator.obj' icon='com/eteks/sweethome3d/io/resources/hotWaterRadiator.png' x='22.099997' y='887.87823' elevation='7.0' angle='4.712389' width='72.0' depth='20.0' height='64.0' modelSize='336022' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#sofa' name='Sofa' creator='eTeks' model='com/eteks/sweethome3d/io/resources/sofa.obj' icon='com/eteks/sweethome3d/io/resources/sofa.png' x='424.64468' y='868.475' angle='1.3073329' width='147.0' depth='87.0' height='87.0' modelSize='148511' dropOnTopElevation='0.3724138'>
    <material name='iris' color='FF953800' shininess='0.0'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#armchair' name='Armchair' creator='eTeks' model='com/eteks/sweethome3d/io/resources/armchair.obj' icon='com/eteks/sweethome3d/io/resources/armchair.png' x='208.41592' y='814.737' angle='5.6041594' width='87.0' depth='92.0' height='87.0' modelSize='104093' dropOnTopElevation='0.37356323'>
    <material name='iris' color='FF953800' shininess='0.0'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#armchair' name='Armchair' creator='eTeks' model='com/eteks/sweethome3d/io/resources/armchair.obj' icon='com/eteks/sweethome3d/io/resources/armchair.png' x='181.6919' y='965.23114' angle='4.076657' width='87.0' depth='92.0' height='87.0' modelSize='104093' dropOnTopElevation='0.37356323'>
    <material name='iris' color='FF953800' shininess='0.0'/>
  </pieceOfFurniture>
  <pieceOfFurniture catalogId='eTeks#bath' name='Bath' creator='eTeks' model='com/eteks/sweethome3d/io/resources/bath.obj' icon='com/eteks/sweethome3d/io/resources/bath.png' x='324.5071' y='355.47086' width='166.0' depth='73.0' height='57.0' modelSize='139580' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#kitchenUpperCabinet' name='Kitchen upper cabinet' creator='eTeks' model='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.obj' icon='com/eteks/sweethome3d/io/resources/kitchenUpperCabinet.png' x='495.91345' y='468.96393' elevation='123.0' angle='1.308997' width='59.761555' depth='42.02399' height='86.200005' modelMirrored='true' color='FF0C3B72' modelSize='11464'/>
  <pieceOfFurniture catalogId='eTeks#texturableCylinder' name='Pipe' creator='eTeks' model='com/eteks/sweethome3d/io/resources/texturableCylinder/texturableCylinder.obj' icon='com/eteks/sweethome3d/io/resources/cylinder.png' x='152.8206' y='499.18167' angle='3.1415927' width='10.0' depth='10.0' height='250.0' color='FFC88A00' modelSize='6600'/>
  <pieceOfFurniture catalogId='eTeks#hotWaterRadiator' name='Hot water radiator' creator='eTeks' model='com/eteks/sweethome3d/io/resources/hotWaterRadiator.obj' icon='com/eteks/sweethome3d/io/resources/hotWaterRadiator.png' x='389.68753' y='495.18167' elevation='7.0' angle='3.1415927' width='72.0' depth='20.0' height='64.0' modelSize='336022' movable='false'/>
  <light catalogId='eTeks#pendantLamp' name='Pendant lamp' creator='eTeks' model='com/eteks/sweethome3d/io/resources/pendantLamp.obj' icon='com/eteks/sweethome3d/io/resources/pendantLamp.png' x='209.84131' y='136.92755' elevation='200.0' angle='3.1415927' width='60.0' depth='60.0' height='50.0' modelSize='15723' dropOnTopElevation='-0.0125' power='0.5'>
    <lightSource x='0.5' y='0.5' z='0.1875' color='00AA9770' diameter='0.16666667'/>
    <material name='white' color='FF406D00' shininess='0.0'/>
  </light>
  <light catalogId='eTeks#pendantLamp' name='Pendant lamp' creator='eTeks' model='com/eteks/sweethome3d/io/resources/pendantLamp.obj' icon='com/eteks/sweethome3d/io/resources/pendantLamp.png' x='74.02823' y='428.59033' elevation='200.0' angle='3.1415927' width='40.0' depth='40.0' height='50.0' modelSize='15723' dropOnTopElevation='-0.0125' power='0.5'>
    <lightSource x='0.5' y='0.5' z='0.1875' color='00AA9770' diameter='0.16666667'/>
    <material name='white' color='FF97887C'/>
  </light>
  <doorOrWindow catalogId='eTeks#door' name='Door' creator='eTeks' model='com/eteks/sweethome3d/io/resources/door.obj' icon='com/eteks/sweethome3d/io/resources/door.png' x='9.702034' y='740.19214' angle='4.712389' width='91.5' depth='14.5' height='208.5' modelSize='13950' movable='false' dropOnTopElevation='-0.004796163' wallThickness='0.51724136' wallDistance='0.06896552' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true' boundToWall='false'>
    <sash xAxis='0.05464481' yAxis='0.5862069' width='0.89071035' startAngle='0.0' endAngle='-1.5707964'/>
    <material name='yellowbrt' color='00000000'/>
  </doorOrWindow>
  <doorOrWindow catalogId='eTeks#door' name='Door' creator='eTeks' model='com/eteks/sweethome3d/io/resources/door.obj' icon='com/eteks/sweethome3d/io/resources/door.png' x='9.702034' y='649.25476' angle='4.712389' width='91.5' depth='14.5' height='208.5' modelMirrored='true' modelSize='13950' movable='false' dropOnTopElevation='-0.004796163' wallThickness='0.51724136' wallDistance='0.06896552' cutOutShape='M0,0 v1 h1 v-1 z' wallCutOutOnBothSides='true' boundToWall='false'>
    <sash xAxis='0.05464481' yAxis='0.5862069' width='0.89071035' startAngle='0.0' endAngle='-1.5707964'/>
    <material name='yellowbrt' color='FF35210B'/>
  </doorOrWindow>
  <wall id='wall0' xStart='143.0706' yStart='508.93167' xEnd='539.76404' yEnd='508.93167' height='250.0' thickness='7.5' pattern='reversedHatchUp' topColor='FF150E07' leftSideColor='FFC88A00' rightSideColor='FF97887C'>
    <baseboard attribute='leftSideBaseboard' thickness='1.0' height='7.0' color='FF0C3B72'/>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0'/>
  </wall>
  <wall id='wall1' wallAtStart='wall11' wallAtEnd='wall2' xStart='4.1' yStart='579.43164' xEnd='4.0' yEnd='315.22086' height='250.0' thickness='16.0' pattern='reversedHatchUp' topColor='FF150E07' rightSideColor='FF97887C'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
  </wall>
  <wall id='wall2' wallAtStart='wall1' wallAtEnd='wall13' xStart='4.0' yStart='315.22086' xEnd='4.0' yEnd='1.1000061' height='250.0' thickness='16.0' pattern='reversedHatchUp' topColor='FF150E07' rightSideColor='FF97887C'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
  </wall>
  <wall id='wall3' wallAtEnd='wall4' xStart='1.0999985' yStart='315.22086' xEnd='143.0706' yEnd='315.22086' height='250.0' thickness='7.5' pattern='reversedHatchUp' topColor='FF150E07' leftSideColor='FF97887C' rightSideColor='FF97887C'>
    <baseboard attribute='leftSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
  </wall>
  <wall id='wall4' wallAtStart='wall3' xStart='143.0706' yStart='315.22086' xEnd='157.44957' yEnd='315.22086' height='250.0' thickness='7.5' pattern='reversedHatchUp' topColor='FF150E07' leftSideColor='FF97887C' rightSideColor='FFC88A00'>
    <baseboard attribute='leftSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF0C3B72'/>
  </wall>
  <wall id='wall5' wallAtStart='wall9' xStart='143.0706' yStart='315.22086' xEnd='487.8594' yEnd='315.22086' height='250.0' thickness='7.5' pattern='reversedHatchUp' topColor='FF150E07' leftSideColor='FF97887C' rightSideColor='FFC88A00'>
    <baseboard attribute='leftSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF0B2C67'/>
  </wall>
  <wall id='wall6' wallAtStart='wall13' wallAtEnd='wall10' xStart='403.69098' yStart='1.0999985' xEnd='487.8594' yEnd='315.22086' height='250.0' thickness='22.0' pattern='reversedHatchUp' topColor='FF150E07' rightSideColor='FF97887C'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
  </wall>
  <wall id='wall7' wallAtStart='wall12' wallAtEnd='wall11' xStart='649.76215' yStart='919.45013' xEnd='4.1' yEnd='1041.9019' height='250.0' thickness='22.0' arcExtent='0.6981317' pattern='reversedHatchUp' topColor='FF150E07' rightSideColor='FF97887C'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
  </wall>
  <wall id='wall8' wallAtEnd='wall9' xStart='143.0706' yStart='579.43164' xEnd='143.0706' yEnd='508.93167' height='250.0' thickness='7.5' pattern='reversedHatchUp' topColor='FF150E07' leftSideColor='FF97887C' rightSideColor='FF97887C'>
    <baseboard attribute='leftSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
  </wall>
  <wall id='wall9' wallAtStart='wall8' wallAtEnd='wall5' xStart='143.0706' yStart='508.93167' xEnd='143.0706' yEnd='315.22086' height='250.0' thickness='7.5' pattern='reversedHatchUp' topColor='FF150E07' leftSideColor='FF97887C' rightSideColor='FFC88A00'>
    <baseboard attribute='leftSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF0C3B72'/>
  </wall>
  <wall id='wall10' wallAtStart='wall6' wallAtEnd='wall12' xStart='487.8594' yStart='315.22086' xEnd='539.76404' yEnd='508.93167' height='250.0' thickness='22.0' pattern='reversedHatchUp' topColor='FF150E07' rightSideColor='FFC88A00'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF0B2C67'/>
  </wall>
  <wall id='wall11' wallAtStart='wall7' wallAtEnd='wall1' xStart='4.1' yStart='1041.9019' xEnd='4.1' yEnd='579.43164' height='250.0' thickness='16.0' pattern='reversedHatchUp' topColor='FF150E07' rightSideColor='FF97887C'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
  </wall>
  <wall id='wall12' wallAtStart='wall10' wallAtEnd='wall7' xStart='539.76404' yStart='508.93167' xEnd='649.76215' yEnd='919.45013' height='250.0' thickness='22.0' pattern='reversedHatchUp' topColor='FF150E07' rightSideColor='FF97887C'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
  </wall>
  <wall id='wall13' wallAtStart='wall2' wallAtEnd='wall6' xStart='4.0' yStart='1.1000061' xEnd='403.69098' yEnd='1.0999985' height='250.0' thickness='16.0' pattern='reversedHatchUp' topColor='FF150E07' rightSideColor='FF97887C'>
    <baseboard attribute='rightSideBaseboard' thickness='1.0' height='7.0' color='FF35210B'/>
  </wall>
  <room name='Bedroom' nameXOffset='-64.18771' nameYOffset='97.50513' areaVisible='true' areaXOffset='47.80374' areaYOffset='97.676025' floorColor='FF360300' ceilingColor='FFEEEEEE'>
    <point x='12.0' y='9.100006'/>
    <point x='12.099998' y='311.47086'/>
    <point x='30.790236' y='311.47086'/>
    <point x='30.790234' y='315.24585'/>
    <point x='123.51024' y='315.24585'/>
    <point x='123.51024' y='311.47086'/>
    <point x='475.46655' y='311.47086'/>
    <point x='394.44653' y='9.099976'/>
  </room>
  <room name='Living room' nameXOffset='-180.06253' nameYOffset='20.48413' areaVisible='true' areaXOffset='-174.52255' areaYOffset='69.456726' floorColor='FF1E1408'>
    <point x='30.790237' y='315.19586'/>
    <point x='30.790237' y='318.97086'/>
    <point x='12.100006' y='318.97086'/>
    <point x='12.099991' y='579.43164'/>
    <point x='12.099991' y='600.9236'/>
    <point x='8.699982' y='600.9236'/>
    <point x='8.699982' y='788.77356'/>
    <point x='12.099991' y='788.77356'/>
    <point x='12.100006' y='1032.4362'/>
    <point x='27.27147' y='1034.7222'/>
    <point x='51.75038' y='1037.7657'/>
    <point x='76.29979' y='1040.1755'/>
    <point x='100.90329' y='1041.9497'/>
    <point x='125.54443' y='1043.0872'/>
    <point x='150.20679' y='1043.5874'/>
    <point x='174.87378' y='1043.4497'/>
    <point x='199.52899' y='1042.6743'/>
    <point x='224.15588' y='1041.2617'/>
    <point x='248.73807' y='1039.2129'/>
    <point x='273.25903' y='1036.529'/>
    <point x='297.70242' y='1033.2124'/>
    <point x='322.0519' y='1029.2648'/>
    <point x='346.2912' y='1024.689'/>
    <point x='370.40405' y='1019.48804'/>
    <point x='394.3744' y='1013.6655'/>
    <point x='418.18616' y='1007.2251'/>
    <point x='441.8235' y='1000.17114'/>
    <point x='465.27063' y='992.50854'/>
    <point x='488.51172' y='984.2423'/>
    <point x='511.53137' y='975.3779'/>
    <point x='534.3141' y='965.9214'/>
    <point x='556.8447' y='955.87897'/>
    <point x='579.10815' y='945.2575'/>
    <point x='601.08954' y='934.0639'/>
    <point x='622.77423' y='922.3057'/>
    <point x='636.9506' y='914.1376'/>
    <point x='529.3808' y='512.68164'/>
    <point x='146.82062' y='512.68164'/>
    <point x='146.82062' y='579.43164'/>
    <point x='139.32062' y='579.43164'/>
    <point x='139.32062' y='422.63165'/>
    <point x='143.04561' y='422.90805'/>
    <point x='143.04561' y='330.18808'/>
    <point x='139.32062' y='330.18808'/>
    <point x='139.32062' y='318.97086'/>
    <point x='123.510254' y='318.97086'/>
    <point x='123.510254' y='315.19586'/>
  </room>
  <room name='Bathroom' nameXOffset='-6.2890625' nameYOffset='-46.81317' areaVisible='true' areaXOffset='2.0963135' areaYOffset='66.035095' floorColor='FF0C3B72'>
    <point x='146.8206' y='318.97086'/>
    <point x='146.8206' y='330.18808'/>
    <point x='143.04561' y='330.18808'/>
    <point x='143.04561' y='422.90805'/>
    <point x='146.8206' y='422.90805'/>
    <point x='146.8206' y='505.18167'/>
    <point x='527.3712' y='505.18167'/>
    <point x='477.47617' y='318.97086'/>
  </room>
  <dimensionLine xStart='12.182316' yStart='320.19104' xEnd='12.182316' yEnd='1032.191' offset='47.334167'/>
  <dimensionLine xStart='12.253357' yStart='11.567413' xEnd='395.25336' yEnd='11.567413' offset='-40.748196'/>
  <dimensionLine xStart='12.125015' yStart='921.67126' xEnd='636.125' yEnd='921.67126' offset='172.71094'/>
  <dimensionLine xStart='395.70364' yStart='12.3315735' xEnd='475.93756' yEnd='311.7686' offset='-43.815044'/>
  <dimensionLine xStart='477.97488' yStart='319.0725' xEnd='527.66815' yEnd='504.53027' offset='-44.666573'/>
  <dimensionLine xStart='525.20544' yStart='512.9371' xEnd='634.9447' yEnd='922.4896' offset='-48.796673'/>
  <dimensionLine xStart='12.888222' yStart='9.19104' xEnd='12.888222' yEnd='312.19104' offset='48.040085'/>
  <label x='625.94684' y='280.6011' angle='1.3089969' color='FF9D0F1B'>
    <textStyle fontSize='30.0'/>
    <text>One bedroom apartment</text>
  </label>
</home>