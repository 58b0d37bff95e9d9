<?xml version='1.0'?>
<home version='7000' wallHeight='250.0' >
  <wall id='w1' xStart='0' yStart='0' xEnd='620' yEnd='0' thickness='10' height='250' wallAtStart='w4' wallAtEnd='w2'/>
  <wall id='w2' xStart='620' yStart='0' xEnd='620' yEnd='310' thickness='10' height='250' wallAtStart='w1' wallAtEnd='w3'/>
  <wall id='w3' xStart='620' yStart='310' xEnd='0' yEnd='310' thickness='10' height='250' wallAtStart='w2' wallAtEnd='w4'/>
  <wall id='w4' xStart='0' yStart='310' xEnd='0' yEnd='0' thickness='10' height='250' wallAtStart='w3' wallAtEnd='w1'/>
  <wall id='w5' xStart='310' yStart='0' xEnd='310' yEnd='310' thickness='10' height='250' />
  <wall id='c1' xStart='620' yStart='100' xEnd='620' yEnd='200' thickness='10' height='250' arcExtent='-1.5707964'/>
  <doorOrWindow name='Door' x='310' y='150' width='90' depth='10' height='210' angle='1.5707964'/>
</home>
