<scene>
  <description text="A mass on an undamped spring to a fixed anchor, slowed only by global drag (b=0.3) acting on absolute velocity, plus a second free particle that just coasts and slows. Numbers carry surrounding spaces."/>
  <scenetag tag="LinearDragTests"/>
  <integrator type="symplectic-euler" dt="0.01"/>
  <duration time="5"/>
  <maxsimfreq max=" 200 "/>
  <particle m=" 1 " px=" 0 " py=" 0 " vx="0" vy="0" fixed=" 1 "/>
  <particle m=" 1" px=" 1.5" py=" 0" vx=" 0" vy=" 1.5" fixed="0"/>
  <particle m=" 0.5 " px=" -1" py="1 " vx=" 1" vy=" 0 " fixed="0"/>
  <edge i=" 0" j="1 "/>
  <springforce edge=" 0 " k=" 16" l0=" 1 "/>
  <dragdamping b=" 0.3"/>
</scene>
