<scene>
  <description text="Three free particles coasting with no forces for 1.005 s with dt 0.01: duration/dt is 100.5, so the step count must be rounded up to 101."/>
  <scenetag tag="InertiaTests"/>
  <integrator type="symplectic-euler" dt="0.01"/>
  <duration time="1.005"/>
  <particle m="1" px="0" py="0" vx="1" vy="0" fixed="0"/>
  <particle m="2" px="0" py="1" vx="0" vy="1" fixed="0"/>
  <particle m="0.2" px="1" py="1" vx="-0.25" vy="0.5" fixed="0"/>
</scene>
