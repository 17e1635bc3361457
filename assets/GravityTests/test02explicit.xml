<scene>
  <description text="An equal-mass binary on a circular mutual orbit about their common centre, both free, drawn with trails on a dark background: one full period (about 12.57 s)."/>
  <scenetag tag="GravityTests"/>
  <integrator type="explicit-euler" dt="0.01"/>
  <duration time="13"/>
  <backgroundcolor r="0.05" g="0.05" b="0.15"/>
  <maxsimfreq max="100"/>
  <particle m="1" px="1" py="0" vx="0" vy="0.5" fixed="0"/>
  <particle m="1" px="-1" py="0" vx="0" vy="-0.5" fixed="0"/>
  <gravitationalforce i="0" j="1" G="1"/>
  <particlepath i="0" duration="6" r="1" g="0.6" b="0.2"/>
  <particlepath i="1" duration="6" r="0.4" g="0.7" b="1"/>
  <particlecolor i="0" r="1" g="0.6" b="0.2"/>
  <particlecolor i="1" r="0.4" g="0.7" b="1"/>
</scene>
