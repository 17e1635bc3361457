<scene>
  <description text="The stiff spring (k=1e6, m=1: omega = 1000 rad/s) with dt = 0.0025, past symplectic Euler's stability limit 2 / omega = 0.002: the run must stop with a diagnostic naming the spring, the limit and a safe dt. The implicit integrators are stable at this dt."/>
  <scenetag tag="HardCases"/>
  <integrator type="symplectic-euler" dt="0.0025"/>
  <duration time="1"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="1.01" py="0" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <springforce edge="0" k="1e6" l0="1"/>
</scene>
