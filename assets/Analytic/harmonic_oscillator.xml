<scene>
  <description text="Undamped harmonic oscillator: a unit mass on a spring (k=100, l0=1) to a fixed anchor, released at rest 0.5 beyond rest length, for one period 2 pi / 10 s. Exact motion: stretch u = 0.5 cos(10 t) along x; the swing never reaches the anchor, so the spring stays linear."/>
  <scenetag tag="Analytic"/>
  <integrator type="symplectic-euler" dt="0.001"/>
  <duration time="0.6283185307179586"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="1.5" py="0" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <springforce edge="0" k="100" l0="1"/>
</scene>
