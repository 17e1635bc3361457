<scene>
  <description text="Two free pairs, each joined by one spring and spinning: the left spring is damped (b=2), the right has b written as 0 explicitly. Damping acts only on the stretching rate, so the damped pair stops vibrating but keeps rotating."/>
  <scenetag tag="SpringDampingTests"/>
  <integrator type="symplectic-euler" dt="0.01"/>
  <duration time="6"/>
  <particle m="1" px="-2" py="0" vx="0" vy="1" fixed="0"/>
  <particle m="1" px="-0.5" py="0" vx="0" vy="-1" fixed="0"/>
  <particle m="1" px="1" py="0" vx="0" vy="1" fixed="0"/>
  <particle m="1" px="2.5" py="0" vx="0" vy="-1" fixed="0"/>
  <edge i="0" j="1"/>
  <edge i="2" j="3"/>
  <springforce edge="0" k="25" l0="1" b="2"/>
  <springforce edge="1" k="25" l0="1" b="0"/>
  <edgecolor i="0" r="0.8" g="0.4" b="0"/>
</scene>
