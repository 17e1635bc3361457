<scene>
  <description text="A hanging chain of four masses from a fixed point under gravity, with a mix of damped springs and one spring with no b attribute at all (default b = 0); released from a tilted straight line."/>
  <scenetag tag="SpringDampingTests"/>
  <integrator type="symplectic-euler" dt="0.0025"/>
  <duration time="2"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="0.5" px="0.5" py="-0.5" vx="0" vy="0" fixed="0"/>
  <particle m="0.5" px="1" py="-1" vx="0" vy="0" fixed="0"/>
  <particle m="0.5" px="1.5" py="-1.5" vx="0" vy="0" fixed="0"/>
  <particle m="0.5" px="2" py="-2" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <edge i="1" j="2"/>
  <edge i="2" j="3"/>
  <edge i="3" j="4"/>
  <springforce edge="0" k="100" l0="0.7" b="0.5"/>
  <springforce edge="1" k="100" l0="0.7"/>
  <springforce edge="2" k="100" l0="0.7" b="0.5"/>
  <springforce edge="3" k="100" l0="0.7" b="1.5"/>
  <simplegravity fx="0" fy="-9.81"/>
</scene>
