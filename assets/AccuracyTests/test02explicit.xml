<scene>
  <description text="A projectile under gravity (0, -10) with a coarse dt = 0.1 over 2.05 s (21 steps, since 20.5 rounds up), where the analytic parabola exposes each integrator's first-order position error."/>
  <scenetag tag="AccuracyTests"/>
  <integrator type="explicit-euler" dt="0.1"/>
  <duration time="2.05"/>
  <particle m="1" px="0" py="0" vx="3" vy="10" fixed="0"/>
  <simplegravity fx="0" fy="-10"/>
</scene>
