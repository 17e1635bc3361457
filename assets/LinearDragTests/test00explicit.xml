<scene>
  <description text="A single particle coasting with linear drag (b=0.5) as the only force: its velocity decays exponentially towards zero."/>
  <scenetag tag="LinearDragTests"/>
  <integrator type="explicit-euler" dt="0.01"/>
  <duration time="3"/>
  <particle m="1" px="0" py="0" vx="3" vy="1" fixed="0"/>
  <dragdamping b="0.5"/>
</scene>
