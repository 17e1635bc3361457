<scene>
  <description text="Zero-rest-length spring (k=4, l0=0, m=1: omega = 2 rad/s): the free particle starts exactly at the fixed anchor (length 0) moving at (1, 0.5). The force -k d is linear and defined everywhere, so the motion is x(t) = v0 sin(2 t) / 2 through the anchor and back, for 2 periods."/>
  <scenetag tag="HardCases"/>
  <integrator type="symplectic-euler" dt="0.001"/>
  <duration time="6.283185307179586"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0" py="0" vx="1" vy="0.5" fixed="0"/>
  <edge i="0" j="1"/>
  <springforce edge="0" k="4" l0="0"/>
</scene>
