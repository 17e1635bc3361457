<scene>
  <description text="Multiple pendulum: seven unit masses in a horizontal chain 1 apart, the first fixed, joined by stiff springs (k=10000, l0=1) and released to swing down under gravity (0, -9.81)."/>
  <scenetag tag="SystemTests"/>
  <integrator type="symplectic-euler" dt="0.01"/>
  <duration time="50"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="1" py="0" vx="0" vy="0" fixed="0"/>
  <particle m="1" px="2" py="0" vx="0" vy="0" fixed="0"/>
  <particle m="1" px="3" py="0" vx="0" vy="0" fixed="0"/>
  <particle m="1" px="4" py="0" vx="0" vy="0" fixed="0"/>
  <particle m="1" px="5" py="0" vx="0" vy="0" fixed="0"/>
  <particle m="1" px="6" py="0" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <edge i="1" j="2"/>
  <edge i="2" j="3"/>
  <edge i="3" j="4"/>
  <edge i="4" j="5"/>
  <edge i="5" j="6"/>
  <springforce edge="0" k="10000" l0="1"/>
  <springforce edge="1" k="10000" l0="1"/>
  <springforce edge="2" k="10000" l0="1"/>
  <springforce edge="3" k="10000" l0="1"/>
  <springforce edge="4" k="10000" l0="1"/>
  <springforce edge="5" k="10000" l0="1"/>
  <simplegravity fx="0" fy="-9.81"/>
</scene>
