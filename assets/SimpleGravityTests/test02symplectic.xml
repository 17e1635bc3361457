<scene>
  <description text="Two uniform gravity elements add up: (0, -9.81) and (2, 4.81) give a net field (2, -5); particles launched from rest and with velocity, 0.2505 s at dt 0.001 so 251 steps (ceil of 250.5)."/>
  <scenetag tag="SimpleGravityTests"/>
  <integrator type="symplectic-euler" dt="0.001"/>
  <duration time="0.2505"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="0"/>
  <particle m="2.5" px="1" py="0" vx="-1" vy="3" fixed="0"/>
  <particle m="0.25" px="0" py="1" vx="0" vy="0" fixed="0"/>
  <simplegravity fx="0" fy="-9.81"/>
  <simplegravity fx="2" fy="4.81"/>
</scene>
