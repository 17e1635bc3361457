<scene>
  <description text="A central particle held by four springs of different stiffness and rest length to four fixed anchors, displaced off-centre with a sideways kick: several springs acting on one particle, in 2D. Tagged particles, spaced numbers, custom radii and colours."/>
  <scenetag tag="SpringTests"/>
  <integrator type="explicit-euler" dt="0.01"/>
  <duration time="4"/>
  <maxsimfreq max="500"/>
  <backgroundcolor r="1" g="1" b="1"/>
  <particle m="1" px="-1" py=" 0" vx="0" vy="0" fixed="1" radius="0.05" tag="anchor_w"/>
  <particle m="1" px=" 1 " py="0" vx="0" vy="0" fixed="1" radius="0.05" tag="anchor_e"/>
  <particle m="1" px="0" py=" -1" vx="0" vy="0" fixed="1" radius="0.05" tag="anchor_s"/>
  <particle m="1" px="0" py="1 " vx="0" vy="0" fixed="1" radius="0.05" tag="anchor_n"/>
  <particle m=" 2" px=" 0.2" py=" 0.1 " vx="0" vy=" 0.8" fixed="0" radius="0.15" tag="bob"/>
  <edge i="0" j="4" radius="0.02"/>
  <edge i="1" j="4" radius="0.02"/>
  <edge i="2" j="4" radius="0.01"/>
  <edge i="3" j="4"/>
  <springforce edge="0" k="20" l0="0.8"/>
  <springforce edge="1" k="10" l0="0.8"/>
  <springforce edge="2" k=" 15 " l0="0.9"/>
  <springforce edge="3" k="5" l0=" 1.2"/>
  <particlecolor i="4" r="0.9" g="0.1" b="0.1"/>
  <particlecolor i="0" r="0.2" g="0.2" b="0.2"/>
  <particlecolor i="1" r="0.2" g="0.2" b="0.2"/>
  <particlecolor i="2" r="0.2" g="0.2" b="0.2"/>
  <particlecolor i="3" r="0.2" g="0.2" b="0.2"/>
  <edgecolor i="0" r="0" g="0" b="1"/>
  <edgecolor i="3" r="0" g="0.6" b="0"/>
</scene>
