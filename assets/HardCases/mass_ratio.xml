<scene>
  <description text="Mass ratio 1e6: a heavy particle (m=1e6) and a light one (m=1), both free, on a spring (k=100, l0=1) released 0.1 beyond rest length. The vibration has omega^2 = k / mu with the reduced mass mu = 1e6 / (1e6 + 1); the heavy particle moves 1e-6 as far as the light one, and momentum is conserved."/>
  <scenetag tag="HardCases"/>
  <integrator type="symplectic-euler" dt="0.01"/>
  <duration time="5"/>
  <particle m="1e6" px="0" py="0" vx="0" vy="0" fixed="0"/>
  <particle m="1" px="1.1" py="0" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <springforce edge="0" k="100" l0="1"/>
</scene>
