<scene>
  <description text="A free star and two planets on opposite sides with gravitation between all three pairs: the planets pull on each other and on the star, and total momentum stays zero."/>
  <scenetag tag="GravityTests"/>
  <integrator type="explicit-euler" dt="0.001"/>
  <duration time="2"/>
  <particle m="100" px="0" py="0" vx="0" vy="-0.02071067811865476" fixed="0" radius="0.2"/>
  <particle m="1" px="2" py="0" vx="0" vy="7.0710678118654755" fixed="0"/>
  <particle m="1" px="-4" py="0" vx="0" vy="-5" fixed="0"/>
  <gravitationalforce i="0" j="1" G="1"/>
  <gravitationalforce i="0" j="2" G="1"/>
  <gravitationalforce i="1" j="2" G="1"/>
</scene>
