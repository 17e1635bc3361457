<scene>
  <description text="Five particles of different masses and no forces: free ones drift at their own constant velocities, two fixed ones stay put; the edges are drawn only and carry no spring, so they must exert nothing."/>
  <scenetag tag="InertiaTests"/>
  <integrator type="symplectic-euler" dt="0.01"/>
  <duration time="2"/>
  <particle m="1" px="0" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="0.5" px="1" py="0" vx="0.5" vy="0.25" fixed="0"/>
  <particle m="3" px="2" py="1" vx="-1" vy="0" fixed="0"/>
  <particle m="10" px="0" py="2" vx="0" vy="-0.5" fixed="1"/>
  <particle m="0.01" px="-1" py="-1" vx="0.3" vy="0.3" fixed="0"/>
  <edge i="0" j="1"/>
  <edge i="1" j="2" radius="0.03"/>
  <edge i="2" j="3"/>
  <edge i="3" j="4"/>
</scene>
