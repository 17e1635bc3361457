<scene>
  <description text="Harmonic oscillator with omega = 1 (k=1, m=1, l0=1) released 0.5 beyond rest length: the exact position is x = 1 + 0.5 cos(t), run for 10 s so the phase and amplitude errors of each integrator can be measured."/>
  <scenetag tag="AccuracyTests"/>
  <integrator type="explicit-euler" dt="0.01"/>
  <duration time="10"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="1.5" py="0" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <springforce edge="0" k="1" l0="1"/>
</scene>
