<?xml version='1.0'?>
<home version='5500' name='Studio.sh3d' camera='topCamera' wallHeight='250.0' furnitureSortedProperty='NAME'>
  <property name='Author' value='Véronique PUYBARET / Emmanuel PUYBARET'/>
  <property name='Copyright' value='Sweet Home 3D, Copyright (c) 2017 Emmanuel PUYBARET / eTeks info@eteks.com'/>
  <property name='License' value='CC-BY Creative Commons Attribution 3.0 Unported license or GNU General Public License'/>
  <property name='TotalArea' value='272682'/>
  <compass x='-137.8389' y='-28.975006' diameter='100.0' northDirection='2.9146998' longitude='0.040724345' latitude='0.8528843' timeZone='Europe/Paris'/>
  <pieceOfFurniture catalogId='eTeks#armchair' name='Armchair' x='680.67426' y='49.562492' angle='1.3089969' width='87.0' depth='92.0' height='87.0'/>
  <pieceOfFurniture catalogId='eTeks#plant' name='Plant' x='449.5003' y='22.75' elevation='40.0' width='45.268295' depth='39.024395' height='64.0'/>
  <pieceOfFurniture catalogId='eTeks#plant' name='Plant' x='474.66577' y='35.75003' elevation='40.0' angle='1.5707964' width='33.0' depth='28.0' height='44.0'/>
  <doorOrWindow catalogId='eTeks#sliderWindow126x200' name='Slider window' x='538.21576' y='120.38' elevation='11.0' width='176.0' depth='32.76075' height='210.0' movable='false' wallThickness='0.7936508'/>
  <doorOrWindow catalogId='eTeks#fixedWindow85x123' name='Fixed window' x='410.5' y='54.024513' elevation='105.0' angle='1.5707964' width='58.0' depth='26.00075' height='116.0' movable='false'/>
  <doorOrWindow catalogId='eTeks#door' name='Door' x='219.50009' y='296.3578' angle='1.5707965' width='92.5' depth='14.500751' height='208.5' movable='false' wallThickness='0.51724136' wallDistance='0.06896552' boundToWall='false'>
    <sash xAxis='0.05464481' yAxis='0.5862069' width='0.89071035' startAngle='0.0' endAngle='-1.5707964'/>
  </doorOrWindow>
  <pieceOfFurniture catalogId='eTeks#washbasinWithCabinet' name='Washbasin with cabinet' x='37.83338' y='295.25' angle='4.712389' width='101.0' depth='52.0' height='97.0' movable='false'/>
  <light catalogId='eTeks#wallUplight' name='Wall uplight' x='61.383377' y='249.75' elevation='165.0' width='24.0' depth='12.0' height='26.0' power='0.5'/>
  <pieceOfFurniture catalogId='eTeks#kitchenUpperCabinet' name='Kitchen upper cabinet' x='130.2134' y='434.7187' elevation='128.0' angle='3.141537' width='60.0' depth='29.0' height='86.200005'/>
  <pieceOfFurniture catalogId='eTeks#fridgeFreezer' name='Fridge &amp; Freezer' x='43.83334' y='44.025173' width='60.0' depth='66.0' height='185.0' modelMirrored='true'/>
  <pieceOfFurniture catalogId='eTeks#sink' name='Sink' x='196.55928' y='42.208893' angle='6.283121' width='120.0' depth='64.0' height='105.5' modelMirrored='true' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#dishwasher' name='Dishwasher' x='350.34036' y='43.005283' width='60.0' depth='64.0' height='85.0'/>
  <pieceOfFurniture catalogId='eTeks#chair' name='Chair' x='167.1601' y='162.24179' width='40.0' depth='42.0' height='90.0'/>
  <pieceOfFurniture catalogId='eTeks#stool' name='Stool' x='375.96265' y='128.20532' angle='1.5707964' width='40.0' depth='40.0' height='46.0'/>
  <light catalogId='eTeks#spotlight' name='Spotlight' x='184.3603' y='220.17' elevation='140.0' angle='2.3561945' width='6.8' depth='9.900001' height='13.1' power='0.5'/>
  <doorOrWindow catalogId='eTeks#doubleWindow126x123' name='Double small window' x='203.80089' y='1.6800089' elevation='105.0' angle='1.7484555E-7' width='132.0' depth='35.360752' height='116.0' movable='false' wallThickness='0.7352941'>
    <sash xAxis='0.015151516' yAxis='0.7352941' width='0.4810606' startAngle='0.0' endAngle='-1.5707964'/>
    <sash xAxis='0.9848485' yAxis='0.7352941' width='0.4810606' startAngle='3.1415927' endAngle='4.712389'/>
  </doorOrWindow>
  <pieceOfFurniture catalogId='eTeks#texturableCylinder' name='Pipe' x='392.53125' y='13.500962' angle='1.5707964' width='6.0' depth='6.0' height='250.0'/>
  <pieceOfFurniture catalogId='eTeks#squareTable' name='Table' x='150.62553' y='195.25' angle='3.1415927' width='155.0' depth='80.0' height='74.0'/>
  <pieceOfFurniture catalogId='eTeks#kitchenUpperCabinet' name='Kitchen upper cabinet' x='100.833374' y='216.09999' elevation='152.0' angle='3.1415927' width='60.0' depth='40.3' height='86.200005' modelMirrored='true'/>
  <pieceOfFurniture catalogId='eTeks#bookcase' name='Bookcase' x='717.30743' y='397.6601' angle='1.5707964' width='100.0' depth='30.0' height='211.0' color='FF010101'/>
  <pieceOfFurniture catalogId='eTeks#bedsideTable' name='Bedside table' x='483.4629' y='430.2093' angle='3.1415577' width='43.0' depth='38.0' height='50.0' color='FF8D0700'/>
  <pieceOfFurniture catalogId='eTeks#tvUnit' name='TV unit' x='679.8071' y='156.19284' width='100.0' depth='52.0' height='93.0'/>
  <light catalogId='eTeks#workLamp' name='Work lamp' x='483.8439' y='429.26724' elevation='50.0' angle='3.6651917' width='12.0' depth='29.5' height='49.3' power='0.5'/>
  <pieceOfFurniture catalogId='eTeks#bed' name='Bed' x='581.0562' y='351.65564' angle='3.1415577' width='144.6' depth='193.1' height='52.8'/>
  <pieceOfFurniture catalogId='eTeks#electricRadiator' name='Electric radiator' x='423.4767' y='135.01181' elevation='20.0' angle='5.9099443E-4' width='37.0' depth='10.0' height='45.0' movable='false'/>
  <pieceOfFurniture catalogId='eTeks#electricRadiator' name='Electric radiator' x='164.275' y='247.82428' elevation='20.0' width='37.0' depth='10.0' height='45.0' movable='false'/>
  <doorOrWindow catalogId='eTeks#frontDoor' name='Front door' x='288.1514' y='454.97778' angle='3.1415927' width='101.5' depth='20.445194' height='208.5' wallThickness='0.7826087'>
    <sash xAxis='0.049261082' yAxis='0.7826087' width='0.9014778' startAngle='0.0' endAngle='-1.5707964'/>
  </doorOrWindow>
  <wall id='wall0' wallAtStart='wall11' wallAtEnd='wall1' xStart='2.8' yStart='-2.9999847' xEnd='410.5' yEnd='-3.0' height='250.0' thickness='26.0'/>
  <wall id='wall1' wallAtStart='wall0' wallAtEnd='wall2' xStart='410.5' yStart='-3.0' xEnd='410.5' yEnd='117.0' height='250.0' thickness='26.0'/>
  <wall id='wall2' wallAtStart='wall1' wallAtEnd='wall3' xStart='410.5' yStart='117.0' xEnd='740.0' yEnd='117.0' height='250.0' thickness='26.0'/>
  <wall id='wall3' wallAtStart='wall2' wallAtEnd='wall14' xStart='740.0' yStart='117.0' xEnd='740.0' yEnd='457.2' height='250.0' thickness='16.0'/>
  <wall id='wall4' wallAtEnd='wall9' xStart='222.00005' yStart='451.8' xEnd='222.00005' yEnd='240.0' height='250.0' thickness='7.5'/>
  <wall id='wall5' wallAtEnd='wall6' xStart='354.16663' yStart='457.1518' xEnd='354.16663' yEnd='289.8926' height='250.0' thickness='7.5'/>
  <wall id='wall6' wallAtStart='wall5' xStart='354.16663' yStart='289.8926' xEnd='428.16663' yEnd='289.8926' height='250.0' thickness='7.5'/>
  <wall id='wall7' wallAtEnd='wall8' xStart='424.0' yStart='-11.884985' xEnd='740.0' yEnd='-11.884985' height='110.0' thickness='7.5'/>
  <wall id='wall8' wallAtStart='wall7' xStart='740.0' yStart='-11.884985' xEnd='740.0' yEnd='104.0' height='110.0' thickness='16.0'/>
  <wall id='wall9' wallAtEnd='wall4' xStart='0.83332825' yStart='240.0' xEnd='222.00005' yEnd='240.0' height='250.0' thickness='7.5'/>
  <wall id='wall10' wallAtStart='wall13' wallAtEnd='wall11' xStart='2.8' yStart='457.2' xEnd='2.8' yEnd='240.0' height='250.0' thickness='16.0'/>
  <wall id='wall11' wallAtStart='wall10' wallAtEnd='wall0' xStart='2.8' yStart='240.0' xEnd='2.8' yEnd='-2.9999847' height='250.0' thickness='16.0'/>
  <wall id='wall12' wallAtStart='wall15' wallAtEnd='wall13' xStart='354.16663' yStart='457.2' xEnd='222.0' yEnd='457.2' height='250.0' thickness='16.0'/>
  <wall id='wall13' wallAtStart='wall12' wallAtEnd='wall10' xStart='222.0' yStart='457.2' xEnd='2.8' yEnd='457.2' height='250.0' thickness='16.0'/>
  <wall id='wall14' wallAtStart='wall3' wallAtEnd='wall15' xStart='740.0' yStart='457.2' xEnd='417.36664' yEnd='457.2' height='250.0' thickness='16.0'/>
  <wall id='wall15' wallAtStart='wall14' wallAtEnd='wall12' xStart='417.36664' yStart='457.2' xEnd='354.16663' yEnd='457.2' height='250.0' thickness='16.0'/>
  <room name='Bathroom' areaVisible='true'>
    <point x='10.833374' y='244.58835'/>
    <point x='10.833374' y='450.0637'/>
    <point x='218.25005' y='450.05212'/>
    <point x='218.25005' y='344.0628'/>
    <point x='222.02504' y='344.0628'/>
    <point x='222.02504' y='250.32947'/>
    <point x='218.25005' y='250.32947'/>
    <point x='218.25005' y='244.58835'/>
  </room>
  <room name='Hall' areaVisible='true'>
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
  <room name='Bedroom' areaVisible='true'>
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
  <room name='Kitchen' areaVisible='true'>
    <point x='397.49994' y='10.000385'/>
    <point x='397.49994' y='129.99646'/>
    <point x='350.41663' y='129.99646'/>
    <point x='350.41663' y='236.25'/>
    <point x='10.833373' y='236.25'/>
    <point x='10.833328' y='10.025236'/>
  </room>
  <room name='Balcony' areaVisible='true' ceilingVisible='false'>
    <point x='732.0' y='-8.134985'/>
    <point x='732.0' y='104.0'/>
    <point x='423.5' y='104.0'/>
    <point x='423.5' y='-8.134985'/>
  </room>
  <label x='352.8322' y='-68.176956' color='FF8D0700'>
    <text>Studio</text>
  </label>
</home>