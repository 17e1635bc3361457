<scene>
  <description text="One mass on a damped spring (k=20, b=1) to a fixed anchor, released stretched: an underdamped oscillation that decays along the spring axis."/>
  <scenetag tag="SpringDampingTests"/>
  <integrator type="explicit-euler" dt="0.01"/>
  <duration time="5"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0" py="-1.6" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <springforce edge="0" k="20" l0="1" b="1"/>
</scene>
