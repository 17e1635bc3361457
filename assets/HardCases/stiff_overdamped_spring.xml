<scene>
  <description text="Stiff overdamped spring (k=1e6, b=3000, m=1: omega = 1000 rad/s, gamma = 3000/s, zeta = 1.5). Theory: explicit Euler stable for h &lt; 4 / (gamma + sqrt(gamma^2 - 4 omega^2)) = 7.64e-4, symplectic Euler for h &lt; 4 / (gamma + sqrt(gamma^2 + 4 omega^2)) = 6.05e-4 (lower than explicit here)."/>
  <scenetag tag="HardCases"/>
  <integrator type="symplectic-euler" dt="0.0005"/>
  <duration time="1"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="1.01" py="0" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <springforce edge="0" k="1e6" l0="1" b="3000"/>
</scene>
