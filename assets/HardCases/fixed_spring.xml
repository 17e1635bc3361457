<scene>
  <description text="Fixed particles joined by a spring: particles 0 (m=0) and 1 (m=1) are fixed, 2 apart, joined by a stretched spring (k=10, l0=1) that must move nothing; a free particle hangs on a spring (k=10, l0=1) from the massless fixed particle 0. Fixed particles never move, whatever their mass, and the free one moves exactly as if the fixed-fixed spring were not there."/>
  <scenetag tag="HardCases"/>
  <integrator type="symplectic-euler" dt="0.01"/>
  <duration time="2"/>
  <particle m="0" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="2" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0" py="-1.5" vx="0.3" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <edge i="0" j="2"/>
  <springforce edge="0" k="10" l0="1"/>
  <springforce edge="1" k="10" l0="1"/>
</scene>
