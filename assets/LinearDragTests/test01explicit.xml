<scene>
  <description text="Drag together with simple gravity: three particles of different mass dropped or thrown approach their own terminal velocities m*g/b; one fixed particle must not move."/>
  <scenetag tag="LinearDragTests"/>
  <integrator type="explicit-euler" dt="0.01"/>
  <duration time="4"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="0"/>
  <particle m="0.5" px="1" py="0" vx="2" vy="3" fixed="0"/>
  <particle m="4" px="2" py="0" vx="0" vy="-5" fixed="0"/>
  <particle m="1" px="3" py="0" vx="0" vy="0" fixed="1"/>
  <simplegravity fx="0" fy="-9.81"/>
  <dragdamping b="0.25"/>
</scene>
