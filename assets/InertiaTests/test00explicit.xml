<scene>
  <description text="A single free particle with no forces at all moves in a straight line at constant velocity; both integrators must be exact."/>
  <scenetag tag="InertiaTests"/>
  <integrator type="explicit-euler" dt="0.01"/>
  <duration time="1"/>
  <particle m="1" px="-1" py="0.5" vx="1.5" vy="-0.75" fixed="0"/>
</scene>
