<scene>
  <description text="Near-collision under gravitation: a star (m=1) and a planet (m=0.001), both free, G (m1 + m2) = 4 pi^2, started at apoapsis of an orbit with a = 1 and e = 0.999: one period (1 s), the planet passes 1e-3 from the star at t = 0.5, where the time scale sqrt(l^3 / (G (m1 + m2))) is 5e-6 s, far below dt = 0.001. The run must stop with a diagnostic naming the close approach."/>
  <scenetag tag="HardCases"/>
  <integrator type="symplectic-euler" dt="0.001"/>
  <duration time="1"/>
  <particle m="1" px="-0.0019970029970029974" py="0" vx="0" vy="-0.00014039104083065731" fixed="0"/>
  <particle m="0.001" px="1.9970029970029974" py="0" vx="0" vy="0.14039104083065732" fixed="0"/>
  <gravitationalforce i="0" j="1" G="39.43897862573171"/>
</scene>
