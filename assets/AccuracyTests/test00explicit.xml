<scene>
  <description text="Accuracy orbit: a body of mass 1 released at (8, 0) with speed 2.236050808 (close to sqrt 5) about a fixed unit centre with G=100 traces an ellipse (semi-major axis about 5, periapsis about 2, period about 7 s) with a known analytic solution; about 71 revolutions."/>
  <scenetag tag="AccuracyTests"/>
  <integrator type="explicit-euler" dt="0.1"/>
  <duration time="500"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="8" py="0" vx="0" vy="2.236050808" fixed="0"/>
  <gravitationalforce i="0" j="1" G="100"/>
</scene>
