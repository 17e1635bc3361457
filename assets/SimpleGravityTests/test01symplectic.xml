<scene>
  <description text="Particles of very different masses under a slanted uniform field (1.5, -3) fall together because the force is m*g; one fixed particle must ignore gravity. Numbers carry surrounding spaces."/>
  <scenetag tag="SimpleGravityTests"/>
  <integrator type="symplectic-euler" dt="0.001"/>
  <duration time="0.5"/>
  <particle m=" 1 " px=" 0.0 " py=" 0.6" vx=" 0 " vy="0 " fixed="0"/>
  <particle m=" 100" px=" 1 " py=" 0.6" vx="0.5 " vy=" 1.0" fixed="0"/>
  <particle m="0.001 " px="2" py=" 0.6 " vx=" -0.5" vy=" 2 " fixed="0"/>
  <particle m=" 5 " px=" -1" py=" 2" vx=" 0" vy=" 0" fixed=" 1"/>
  <simplegravity fx=" 1.5" fy=" -3 "/>
</scene>
