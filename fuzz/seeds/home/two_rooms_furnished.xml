<?xml version='1.0'?>
<home version='7000' wallHeight='250.0' name='Two rooms'>
  <wall id='w1' xStart='-5' yStart='-5' xEnd='615' yEnd='-5' thickness='10' height='250' wallAtStart='w4' wallAtEnd='w2'/>
  <wall id='w2' xStart='615' yStart='-5' xEnd='615' yEnd='305' thickness='10' height='250' wallAtStart='w1' wallAtEnd='w3'/>
  <wall id='w3' xStart='615' yStart='305' xEnd='-5' yEnd='305' thickness='10' height='250' wallAtStart='w2' wallAtEnd='w4'/>
  <wall id='w4' xStart='-5' yStart='305' xEnd='-5' yEnd='-5' thickness='10' height='250' wallAtStart='w3' wallAtEnd='w1'/>
  <wall id='w5' xStart='305' yStart='0' xEnd='305' yEnd='300' thickness='10' height='250' />
  <room id='room-left' name='Left' ><point x='0' y='0'/><point x='300' y='0'/><point x='300' y='300'/><point x='0' y='300'/></room>
  <room id='room-right' name='Right' ><point x='310' y='0'/><point x='610' y='0'/><point x='610' y='300'/><point x='310' y='300'/></room>
  <compass x='-100' y='50' diameter='100' northDirection='0.5235988'/>
  <doorOrWindow name='Door' x='305' y='150' width='90' depth='10' height='210' angle='1.5707964' doorOrWindow='true'/>
  <doorOrWindow name='Front door' x='615' y='150' width='90' depth='10' height='210' angle='1.5707964' wallThickness='1' wallDistance='0'>
    <sash xAxis='0.05' yAxis='0.5' width='0.9' startAngle='0' endAngle='-1.5707964'/>
  </doorOrWindow>
  <doorOrWindow name='Window' x='150' y='-5' width='100' depth='10' height='120' elevation='90'/>
  <pieceOfFurniture name='Wardrobe' x='520' y='30' width='150' depth='60' height='200' catalogId='eTeks#wardrobe'/>
  <pieceOfFurniture name='Outlet' x='100' y='2' width='8' depth='4' height='8' elevation='30'/>
  <light name='Pendant lamp' x='150' y='150' width='40' depth='40' height='30' elevation='200' power='0.5'>
    <lightSource x='0.5' y='0.5' z='0.5' color='FFFFFF'/>
  </light>
  <furnitureGroup name='Dining' x='150' y='200' width='160' height='90' depth='120'>
  <pieceOfFurniture name='Table' x='150' y='200' width='120' depth='80' height='75' />
  <pieceOfFurniture name='Chair' x='150' y='150' width='40' depth='40' height='90' angle='3.1415927'/>
  </furnitureGroup>
  <pieceOfFurniture name='Ghost' x='50' y='250' width='40' depth='40' height='90' visible='false'/>
  <pieceOfFurniture name='Rug' x='450' y='200' width='200' depth='100' height='1' />
  <label x='150' y='100'><text>Two rooms</text></label>
</home>
