<scene>
  <description text="Stiff underdamped spring (k=1e6, b=200, m=1: omega = 1000 rad/s, gamma = 200/s, zeta = 0.1) to a fixed anchor. Theory: explicit Euler stable for h &lt; gamma / omega^2 = 2e-4, symplectic Euler for h &lt; 4 / (gamma + sqrt(gamma^2 + 4 omega^2)) = 1.81e-3."/>
  <scenetag tag="HardCases"/>
  <integrator type="symplectic-euler" dt="0.001"/>
  <duration time="1"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="1.01" py="0" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <springforce edge="0" k="1e6" l0="1" b="200"/>
</scene>
