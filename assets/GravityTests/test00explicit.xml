<scene>
  <description text="Sun and earth: a free sun of mass 0.331436e6 at the origin and an earth of mass 1 on a near-circular one-year orbit; explicit Euler spirals outward while symplectic Euler stays on the orbit."/>
  <scenetag tag="GravityTests"/>
  <integrator type="explicit-euler" dt="0.001"/>
  <duration time="4"/>
  <particle m="0.331436e6" px="0" py="0" vx="0" vy="0" fixed="0" radius="0.2"/>
  <particle m="1" px="1" py="0" vx="0" vy="6.28316" fixed="0" radius="0.05"/>
  <gravitationalforce i="0" j="1" G="0.000118419"/>
  <particlecolor i="0" r="1" g="0.85" b="0"/>
  <particlecolor i="1" r="0" g="0.3" b="1"/>
</scene>
