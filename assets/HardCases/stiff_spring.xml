<scene>
  <description text="Stiff spring, k/m = 1e6 (k=1e6, m=1, l0=1) to a fixed anchor, released 0.01 beyond rest length: omega = 1000 rad/s, so dt = 0.001 gives h omega = 1. Symplectic Euler is stable (limit h omega &lt; 2), explicit Euler is not (its energy doubles every step), both implicit integrators are."/>
  <scenetag tag="HardCases"/>
  <integrator type="symplectic-euler" dt="0.001"/>
  <duration time="1"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="1.01" py="0" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <springforce edge="0" k="1e6" l0="1"/>
</scene>
