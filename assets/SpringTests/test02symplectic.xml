<scene>
  <springforce edge="0" k="40" l0="1"/>
  <springforce edge="1" k="40" l0="1"/>
  <springforce edge="2" k="30" l0="1.1"/>
  <integrator type="symplectic-euler" dt="0.005"/>
  <duration time="3"/>
  <edge i="0" j="1"/>
  <edge i="1" j="2"/>
  <edge i="2" j="0"/>
  <description text="A free-floating triangle of three unequal masses joined by undamped springs, spinning and translating with one spring compressed: no fixed particle, so total momentum is conserved. Element order is shuffled on purpose."/>
  <scenetag tag="SpringTests"/>
  <particle m="1" px="0" py="0" vx="0.2" vy="-0.5" fixed="0"/>
  <particle m="2" px="1.2" py="0" vx="0.2" vy="0.7" fixed="0"/>
  <particle m="1.5" px="0.5" py="0.8" vx="-0.4" vy="0" fixed="0"/>
</scene>
