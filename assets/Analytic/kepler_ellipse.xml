<scene>
  <description text="Kepler ellipse: a star (m=1) and a planet (m=0.1), both free, attracting by gravitation with G (m1 + m2) = 4 pi^2, started at periapsis with the centre of mass at rest at the origin: semi-major axis 1, eccentricity 0.3, period 1 s, one orbit. Exact motion from Kepler's equation; momentum and angular momentum are conserved."/>
  <scenetag tag="Analytic"/>
  <integrator type="symplectic-euler" dt="0.001"/>
  <duration time="1"/>
  <particle m="1" px="-0.06363636363636363" py="0" vx="0" vy="-0.7784125680890366" fixed="0"/>
  <particle m="0.1" px="0.6363636363636364" py="0" vx="0" vy="7.784125680890366" fixed="0"/>
  <gravitationalforce i="0" j="1" G="35.88947054941585"/>
</scene>
