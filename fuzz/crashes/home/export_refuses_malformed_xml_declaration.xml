<?xml ver(sion='1.0'?>
<home>
  <room name='Den'><point x='0' y='0'/><point x='300' y='0'/><point x='300' y='300'/><point x='0' y='300'/></room>
</home>
