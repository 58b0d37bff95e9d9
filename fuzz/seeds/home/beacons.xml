<?xml version='1.0'?>
<home version='7000' wallHeight='250.0' >
  <room id='room-left' name='Left' ><point x='0' y='0'/><point x='300' y='0'/><point x='300' y='300'/><point x='0' y='300'/></room>
  <room id='room-right' name='Right' ><point x='310' y='0'/><point x='610' y='0'/><point x='610' y='300'/><point x='310' y='300'/></room>
  <doorOrWindow name='Door' x='305' y='150' width='90' depth='10' height='210' angle='1.5707964'/>
  <pieceOfFurniture name='Outlet' x='2' y='100' width='8' depth='4' height='8' elevation='30' angle='1.5707964'/>
  <pieceOfFurniture id='sappo-beacon-B1' catalogId='sappo#beacon' name='B1 sappo beacon' creator='sappo' model='sappo/beacon.obj' x='2.000' y='150.000' elevation='167' angle='4.7123890' width='8' depth='4' height='6' movable='false' color='FF1E64C8'>
    <property name='sappo.room' value='left'/>
    <property name='sappo.arc_deg' value='90'/>
    <property name='sappo.tilt_deg' value='0'/>
    <property name='sappo.cone_deg' value='30'/>
    <property name='sappo.range_m' value='9'/>
    <property name='sappo.transducer' value='hc-sr04'/>
  </pieceOfFurniture>
  <label id='sappo-label-B1' x='15.000' y='150.000' angle='4.7123890' elevation='176' pitch='0' color='FF1E64C8'>
    <property name='sappo.label' value='B1'/>
    <text>B1</text>
  </label>
  <pieceOfFurniture id='sappo-beacon-B2' catalogId='sappo#beacon' name='B2 sappo beacon' creator='sappo' model='sappo/beacon.obj' x='608.000' y='150.000' elevation='167' angle='1.5707963' width='8' depth='4' height='6' movable='false' color='FF1E64C8'>
    <property name='sappo.room' value='right'/>
    <property name='sappo.arc_deg' value='90'/>
    <property name='sappo.tilt_deg' value='0'/>
    <property name='sappo.cone_deg' value='30'/>
    <property name='sappo.range_m' value='9'/>
    <property name='sappo.transducer' value='hc-sr04'/>
  </pieceOfFurniture>
  <label id='sappo-label-B2' x='595.000' y='150.000' angle='1.5707963' elevation='176' pitch='0' color='FF1E64C8'>
    <property name='sappo.label' value='B2'/>
    <text>B2</text>
  </label>
</home>
