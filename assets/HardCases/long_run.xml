<scene>
  <description text="Long run for energy drift: the harmonic oscillator (k=1, m=1, l0=1, released 0.5 beyond rest length, omega = 1 rad/s) for 1e6 steps of dt = 0.001 (1000 s, 159 periods). Symplectic Euler's energy stays within h omega / 2 of its start, with no drift."/>
  <scenetag tag="HardCases"/>
  <integrator type="symplectic-euler" dt="0.001"/>
  <duration time="1000"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="1.5" py="0" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <springforce edge="0" k="1" l0="1"/>
</scene>
