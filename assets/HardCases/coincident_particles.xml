<scene>
  <description text="A spring (k=10, l0=1) whose two particles start at the same point, at rest: its direction is undefined there, and so is its force (of size k l0). Every integrator must stop at step 1 with a diagnostic naming the spring's edge and the two particles."/>
  <scenetag tag="HardCases"/>
  <integrator type="symplectic-euler" dt="0.01"/>
  <duration time="1"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="0"/>
  <edge i="0" j="1"/>
  <springforce edge="0" k="10" l0="1"/>
</scene>
