<scene>
  <description text="One mass on a single undamped spring to a fixed anchor, released stretched by 0.5: a 1D harmonic oscillation along the spring (k=10, l0=1)."/>
  <scenetag tag="SpringTests"/>
  <integrator type="explicit-euler" dt="0.01"/>
  <duration time="5"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="1.5" py="0" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <springforce edge="0" k="10" l0="1"/>
</scene>
