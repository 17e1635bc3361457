<scene>
  <description text="Projectile with linear drag: a unit mass launched from the origin at (10, 10) m/s under gravity (0, -9.81) with drag b=1 (gamma = 1/s, terminal velocity (0, -9.81)), for 2 pi s. Exact motion: v = v_inf + (v0 - v_inf) exp(-t), x = v_inf t + (v0 - v_inf) (1 - exp(-t))."/>
  <scenetag tag="Analytic"/>
  <integrator type="symplectic-euler" dt="0.001"/>
  <duration time="6.283185307179586"/>
  <particle m="1" px="0" py="0" vx="10" vy="10" fixed="0"/>
  <simplegravity fx="0" fy="-9.81"/>
  <dragdamping b="1"/>
</scene>
