<?xml version='1.0'?>
<home version='7000' wallHeight='250.0' >
  <level id='l0' name='Ground' elevation='0' floorThickness='12' height='250' elevationIndex='0'/>
  <level id='l1' name='Upstairs' elevation='262' floorThickness='12' height='240' elevationIndex='1'/>
  <room id='room-hall' name='Hall' level='l0'><point x='0' y='0'/><point x='300' y='0'/><point x='300' y='300'/><point x='0' y='300'/></room>
  <room id='room-den' name='Den' level='l0'><point x='310' y='0'/><point x='610' y='0'/><point x='610' y='300'/><point x='310' y='300'/></room>
  <doorOrWindow name='Door' x='305' y='150' width='90' depth='10' height='210' level='l0' angle='1.5707964'/>
  <wall id='a1' xStart='0' yStart='0' xEnd='400' yEnd='0' thickness='10' height='250' level='l1' wallAtStart='a2' wallAtEnd='a2'/>
  <wall id='a2' xStart='400' yStart='0' xEnd='0' yEnd='0' thickness='10' height='250' level='l1' wallAtStart='a1' wallAtEnd='a1' arcExtent='3.14159265'/>
  <room id='room-loft' name='Loft' level='l1'><point x='0' y='0'/><point x='700' y='0'/><point x='700' y='400'/><point x='0' y='400'/></room>
  <pieceOfFurniture name='Bed' x='200' y='200' width='160' depth='200' height='50' level='l1' angle='0.7853982'/>
  <pieceOfFurniture name='Socket' x='698' y='200' width='8' depth='4' height='8' level='l1'/>
</home>
