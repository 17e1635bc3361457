<scene>
  <description text="A projectile thrown up and to the right under uniform gravity (0, -9.81): checks the constant-acceleration update of both integrators."/>
  <scenetag tag="SimpleGravityTests"/>
  <integrator type="symplectic-euler" dt="0.01"/>
  <duration time="1"/>
  <particle m="1" px="0" py="0" vx="2" vy="5" fixed="0"/>
  <simplegravity fx="0" fy="-9.81"/>
</scene>
