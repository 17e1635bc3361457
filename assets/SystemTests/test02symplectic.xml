<scene>
  <description text="A small 5 x 5 cloth hanging from its two top corners: damped structural springs, shear springs along one diagonal, gravity and air drag all act at once; every visual element is set."/>
  <scenetag tag="SystemTests"/>
  <integrator type="symplectic-euler" dt="0.001"/>
  <duration time="1"/>
  <maxsimfreq max="1000"/>
  <backgroundcolor r="0.9" g="0.9" b="0.85"/>
  <particle m="0.1" px="0" py="0" vx="0" vy="0" fixed="1" radius="0.04" tag="corner"/>
  <particle m="0.1" px="0.25" py="0" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.5" py="0" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.75" py="0" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="1" py="0" vx="0" vy="0" fixed="1" radius="0.04" tag="corner"/>
  <particle m="0.1" px="0" py="-0.25" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.25" py="-0.25" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.5" py="-0.25" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.75" py="-0.25" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="1" py="-0.25" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0" py="-0.5" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.25" py="-0.5" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.5" py="-0.5" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.75" py="-0.5" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="1" py="-0.5" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0" py="-0.75" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.25" py="-0.75" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.5" py="-0.75" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.75" py="-0.75" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="1" py="-0.75" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0" py="-1" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.25" py="-1" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.5" py="-1" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="0.75" py="-1" vx="0" vy="0" fixed="0" radius="0.04"/>
  <particle m="0.1" px="1" py="-1" vx="0" vy="0" fixed="0" radius="0.04"/>
  <edge i="0" j="1" radius="0.01"/>
  <edge i="0" j="5" radius="0.01"/>
  <edge i="1" j="2" radius="0.01"/>
  <edge i="1" j="6" radius="0.01"/>
  <edge i="2" j="3" radius="0.01"/>
  <edge i="2" j="7" radius="0.01"/>
  <edge i="3" j="4" radius="0.01"/>
  <edge i="3" j="8" radius="0.01"/>
  <edge i="4" j="9" radius="0.01"/>
  <edge i="5" j="6" radius="0.01"/>
  <edge i="5" j="10" radius="0.01"/>
  <edge i="6" j="7" radius="0.01"/>
  <edge i="6" j="11" radius="0.01"/>
  <edge i="7" j="8" radius="0.01"/>
  <edge i="7" j="12" radius="0.01"/>
  <edge i="8" j="9" radius="0.01"/>
  <edge i="8" j="13" radius="0.01"/>
  <edge i="9" j="14" radius="0.01"/>
  <edge i="10" j="11" radius="0.01"/>
  <edge i="10" j="15" radius="0.01"/>
  <edge i="11" j="12" radius="0.01"/>
  <edge i="11" j="16" radius="0.01"/>
  <edge i="12" j="13" radius="0.01"/>
  <edge i="12" j="17" radius="0.01"/>
  <edge i="13" j="14" radius="0.01"/>
  <edge i="13" j="18" radius="0.01"/>
  <edge i="14" j="19" radius="0.01"/>
  <edge i="15" j="16" radius="0.01"/>
  <edge i="15" j="20" radius="0.01"/>
  <edge i="16" j="17" radius="0.01"/>
  <edge i="16" j="21" radius="0.01"/>
  <edge i="17" j="18" radius="0.01"/>
  <edge i="17" j="22" radius="0.01"/>
  <edge i="18" j="19" radius="0.01"/>
  <edge i="18" j="23" radius="0.01"/>
  <edge i="19" j="24" radius="0.01"/>
  <edge i="20" j="21" radius="0.01"/>
  <edge i="21" j="22" radius="0.01"/>
  <edge i="22" j="23" radius="0.01"/>
  <edge i="23" j="24" radius="0.01"/>
  <edge i="0" j="6" radius="0.005"/>
  <edge i="1" j="7" radius="0.005"/>
  <edge i="2" j="8" radius="0.005"/>
  <edge i="3" j="9" radius="0.005"/>
  <edge i="5" j="11" radius="0.005"/>
  <edge i="6" j="12" radius="0.005"/>
  <edge i="7" j="13" radius="0.005"/>
  <edge i="8" j="14" radius="0.005"/>
  <edge i="10" j="16" radius="0.005"/>
  <edge i="11" j="17" radius="0.005"/>
  <edge i="12" j="18" radius="0.005"/>
  <edge i="13" j="19" radius="0.005"/>
  <edge i="15" j="21" radius="0.005"/>
  <edge i="16" j="22" radius="0.005"/>
  <edge i="17" j="23" radius="0.005"/>
  <edge i="18" j="24" radius="0.005"/>
  <springforce edge="0" k="50" l0="0.25" b="0.05"/>
  <springforce edge="1" k="50" l0="0.25" b="0.05"/>
  <springforce edge="2" k="50" l0="0.25" b="0.05"/>
  <springforce edge="3" k="50" l0="0.25" b="0.05"/>
  <springforce edge="4" k="50" l0="0.25" b="0.05"/>
  <springforce edge="5" k="50" l0="0.25" b="0.05"/>
  <springforce edge="6" k="50" l0="0.25" b="0.05"/>
  <springforce edge="7" k="50" l0="0.25" b="0.05"/>
  <springforce edge="8" k="50" l0="0.25" b="0.05"/>
  <springforce edge="9" k="50" l0="0.25" b="0.05"/>
  <springforce edge="10" k="50" l0="0.25" b="0.05"/>
  <springforce edge="11" k="50" l0="0.25" b="0.05"/>
  <springforce edge="12" k="50" l0="0.25" b="0.05"/>
  <springforce edge="13" k="50" l0="0.25" b="0.05"/>
  <springforce edge="14" k="50" l0="0.25" b="0.05"/>
  <springforce edge="15" k="50" l0="0.25" b="0.05"/>
  <springforce edge="16" k="50" l0="0.25" b="0.05"/>
  <springforce edge="17" k="50" l0="0.25" b="0.05"/>
  <springforce edge="18" k="50" l0="0.25" b="0.05"/>
  <springforce edge="19" k="50" l0="0.25" b="0.05"/>
  <springforce edge="20" k="50" l0="0.25" b="0.05"/>
  <springforce edge="21" k="50" l0="0.25" b="0.05"/>
  <springforce edge="22" k="50" l0="0.25" b="0.05"/>
  <springforce edge="23" k="50" l0="0.25" b="0.05"/>
  <springforce edge="24" k="50" l0="0.25" b="0.05"/>
  <springforce edge="25" k="50" l0="0.25" b="0.05"/>
  <springforce edge="26" k="50" l0="0.25" b="0.05"/>
  <springforce edge="27" k="50" l0="0.25" b="0.05"/>
  <springforce edge="28" k="50" l0="0.25" b="0.05"/>
  <springforce edge="29" k="50" l0="0.25" b="0.05"/>
  <springforce edge="30" k="50" l0="0.25" b="0.05"/>
  <springforce edge="31" k="50" l0="0.25" b="0.05"/>
  <springforce edge="32" k="50" l0="0.25" b="0.05"/>
  <springforce edge="33" k="50" l0="0.25" b="0.05"/>
  <springforce edge="34" k="50" l0="0.25" b="0.05"/>
  <springforce edge="35" k="50" l0="0.25" b="0.05"/>
  <springforce edge="36" k="50" l0="0.25" b="0.05"/>
  <springforce edge="37" k="50" l0="0.25" b="0.05"/>
  <springforce edge="38" k="50" l0="0.25" b="0.05"/>
  <springforce edge="39" k="50" l0="0.25" b="0.05"/>
  <springforce edge="40" k="20" l0="0.3535533905932738"/>
  <springforce edge="41" k="20" l0="0.3535533905932738"/>
  <springforce edge="42" k="20" l0="0.3535533905932738"/>
  <springforce edge="43" k="20" l0="0.3535533905932738"/>
  <springforce edge="44" k="20" l0="0.3535533905932738"/>
  <springforce edge="45" k="20" l0="0.3535533905932738"/>
  <springforce edge="46" k="20" l0="0.3535533905932738"/>
  <springforce edge="47" k="20" l0="0.3535533905932738"/>
  <springforce edge="48" k="20" l0="0.3535533905932738"/>
  <springforce edge="49" k="20" l0="0.3535533905932738"/>
  <springforce edge="50" k="20" l0="0.3535533905932738"/>
  <springforce edge="51" k="20" l0="0.3535533905932738"/>
  <springforce edge="52" k="20" l0="0.3535533905932738"/>
  <springforce edge="53" k="20" l0="0.3535533905932738"/>
  <springforce edge="54" k="20" l0="0.3535533905932738"/>
  <springforce edge="55" k="20" l0="0.3535533905932738"/>
  <simplegravity fx="0" fy="-9.81"/>
  <dragdamping b="0.02"/>
  <particlecolor i="0" r="0" g="0" b="0"/>
  <particlecolor i="4" r="0" g="0" b="0"/>
  <particlepath i="22" duration="1" r="0.8" g="0" b="0.8"/>
  <edgecolor i="0" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="2" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="4" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="6" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="8" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="10" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="12" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="14" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="16" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="18" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="20" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="22" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="24" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="26" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="28" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="30" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="32" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="34" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="36" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="38" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="40" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="42" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="44" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="46" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="48" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="50" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="52" r="0.3" g="0.3" b="0.6"/>
  <edgecolor i="54" r="0.3" g="0.3" b="0.6"/>
</scene>
