<scene>
  <description text="Creative scene, an orrery: a sun holds a planet on a circular orbit and a comet on an eccentric one, and symplectic Euler keeps both closed lap after lap (their trails are one period long). A spinning space station, a hub and ring on damped springs, is launched stretched: it breathes, the tide flexes it, and its spring damping settles it. Light dust grains feel the drag a hundred times more than the heavy bodies and spiral inward."/>
  <scenetag tag="Creative"/>
  <integrator type="symplectic-euler" dt="0.001"/>
  <duration time="10"/>
  <backgroundcolor r="0.02" g="0.025" b="0.07"/>
  <dragdamping b="0.002"/>
  <particle m="1000" px="0" py="0" vx="0.0141575" vy="-0.0032447" fixed="0" radius="0.17"/>
  <particle m="1" px="1" py="0" vx="-0" vy="6.32456" fixed="0" radius="0.07"/>
  <particle m="1" px="0.6" py="0" vx="0" vy="10.5409" fixed="0" radius="0.045"/>
  <particle m="0.5" px="-1.55563" py="1.55563" vx="-3.01511" vy="-3.01511" fixed="0" radius="0.04"/>
  <particle m="0.5" px="-1.30563" py="1.55563" vx="-3.01511" vy="-2.39011" fixed="0" radius="0.028"/>
  <particle m="0.5" px="-1.37886" py="1.73241" vx="-3.45706" vy="-2.57317" fixed="0" radius="0.028"/>
  <particle m="0.5" px="-1.55563" py="1.80563" vx="-3.64011" vy="-3.01511" fixed="0" radius="0.028"/>
  <particle m="0.5" px="-1.73241" py="1.73241" vx="-3.45706" vy="-3.45706" fixed="0" radius="0.028"/>
  <particle m="0.5" px="-1.80563" py="1.55563" vx="-3.01511" vy="-3.64011" fixed="0" radius="0.028"/>
  <particle m="0.5" px="-1.73241" py="1.37886" vx="-2.57317" vy="-3.45706" fixed="0" radius="0.028"/>
  <particle m="0.5" px="-1.55563" py="1.30563" vx="-2.39011" vy="-3.01511" fixed="0" radius="0.028"/>
  <particle m="0.5" px="-1.37886" py="1.37886" vx="-2.57317" vy="-2.57317" fixed="0" radius="0.028"/>
  <particle m="0.0293" px="0.532952" py="2.33755" vx="-3.98238" vy="0.907966" fixed="0" radius="0.018"/>
  <particle m="0.0254" px="1.38222" py="0.74553" vx="-2.39583" vy="4.44188" fixed="0" radius="0.018"/>
  <particle m="0.0232" px="-1.68008" py="-1.51545" vx="2.81621" vy="-3.12216" fixed="0" radius="0.018"/>
  <particle m="0.044" px="2.04669" py="-0.315967" vx="0.670535" vy="4.34342" fixed="0" radius="0.018"/>
  <particle m="0.0283" px="-1.56287" py="0.58803" vx="-1.72353" vy="-4.58082" fixed="0" radius="0.018"/>
  <particle m="0.0281" px="0.624127" py="-1.66174" vx="4.44392" vy="1.66908" fixed="0" radius="0.018"/>
  <particle m="0.0467" px="-0.184886" py="2.06592" vx="-4.37396" vy="-0.39144" fixed="0" radius="0.018"/>
  <particle m="0.0489" px="-2.06287" py="0.420188" vx="-0.870011" vy="-4.27123" fixed="0" radius="0.018"/>
  <particle m="0.0472" px="0.689216" py="1.58686" vx="-4.41035" vy="1.91554" fixed="0" radius="0.018"/>
  <particle m="0.0404" px="-1.53671" py="2.14978" vx="-3.16512" vy="-2.26251" fixed="0" radius="0.018"/>
  <edge i="3" j="4" radius="0.009"/>
  <edge i="4" j="5" radius="0.011"/>
  <edge i="3" j="5" radius="0.009"/>
  <edge i="5" j="6" radius="0.011"/>
  <edge i="3" j="6" radius="0.009"/>
  <edge i="6" j="7" radius="0.011"/>
  <edge i="3" j="7" radius="0.009"/>
  <edge i="7" j="8" radius="0.011"/>
  <edge i="3" j="8" radius="0.009"/>
  <edge i="8" j="9" radius="0.011"/>
  <edge i="3" j="9" radius="0.009"/>
  <edge i="9" j="10" radius="0.011"/>
  <edge i="3" j="10" radius="0.009"/>
  <edge i="10" j="11" radius="0.011"/>
  <edge i="3" j="11" radius="0.009"/>
  <edge i="11" j="4" radius="0.011"/>
  <springforce edge="0" k="60.0" l0="0.18" b="0.3"/>
  <springforce edge="1" k="60.0" l0="0.137766" b="0.3"/>
  <springforce edge="2" k="60.0" l0="0.18" b="0.3"/>
  <springforce edge="3" k="60.0" l0="0.137766" b="0.3"/>
  <springforce edge="4" k="60.0" l0="0.18" b="0.3"/>
  <springforce edge="5" k="60.0" l0="0.137766" b="0.3"/>
  <springforce edge="6" k="60.0" l0="0.18" b="0.3"/>
  <springforce edge="7" k="60.0" l0="0.137766" b="0.3"/>
  <springforce edge="8" k="60.0" l0="0.18" b="0.3"/>
  <springforce edge="9" k="60.0" l0="0.137766" b="0.3"/>
  <springforce edge="10" k="60.0" l0="0.18" b="0.3"/>
  <springforce edge="11" k="60.0" l0="0.137766" b="0.3"/>
  <springforce edge="12" k="60.0" l0="0.18" b="0.3"/>
  <springforce edge="13" k="60.0" l0="0.137766" b="0.3"/>
  <springforce edge="14" k="60.0" l0="0.18" b="0.3"/>
  <springforce edge="15" k="60.0" l0="0.137766" b="0.3"/>
  <gravitationalforce i="0" j="1" G="0.04"/>
  <gravitationalforce i="0" j="2" G="0.04"/>
  <gravitationalforce i="0" j="3" G="0.04"/>
  <gravitationalforce i="0" j="4" G="0.04"/>
  <gravitationalforce i="0" j="5" G="0.04"/>
  <gravitationalforce i="0" j="6" G="0.04"/>
  <gravitationalforce i="0" j="7" G="0.04"/>
  <gravitationalforce i="0" j="8" G="0.04"/>
  <gravitationalforce i="0" j="9" G="0.04"/>
  <gravitationalforce i="0" j="10" G="0.04"/>
  <gravitationalforce i="0" j="11" G="0.04"/>
  <gravitationalforce i="0" j="12" G="0.04"/>
  <gravitationalforce i="0" j="13" G="0.04"/>
  <gravitationalforce i="0" j="14" G="0.04"/>
  <gravitationalforce i="0" j="15" G="0.04"/>
  <gravitationalforce i="0" j="16" G="0.04"/>
  <gravitationalforce i="0" j="17" G="0.04"/>
  <gravitationalforce i="0" j="18" G="0.04"/>
  <gravitationalforce i="0" j="19" G="0.04"/>
  <gravitationalforce i="0" j="20" G="0.04"/>
  <gravitationalforce i="0" j="21" G="0.04"/>
  <particlecolor i="0" r="1.0" g="0.78" b="0.25"/>
  <particlecolor i="1" r="0.35" g="0.62" b="1.0"/>
  <particlecolor i="2" r="0.85" g="1.0" b="1.0"/>
  <particlecolor i="3" r="0.9" g="0.95" b="1.0"/>
  <particlecolor i="4" r="0.75" g="0.85" b="0.95"/>
  <particlecolor i="5" r="0.75" g="0.85" b="0.95"/>
  <particlecolor i="6" r="0.75" g="0.85" b="0.95"/>
  <particlecolor i="7" r="0.75" g="0.85" b="0.95"/>
  <particlecolor i="8" r="0.75" g="0.85" b="0.95"/>
  <particlecolor i="9" r="0.75" g="0.85" b="0.95"/>
  <particlecolor i="10" r="0.75" g="0.85" b="0.95"/>
  <particlecolor i="11" r="0.75" g="0.85" b="0.95"/>
  <particlecolor i="12" r="1.0" g="0.65" b="0.299"/>
  <particlecolor i="13" r="1.0" g="0.54" b="0.134"/>
  <particlecolor i="14" r="1.0" g="0.591" b="0.101"/>
  <particlecolor i="15" r="1.0" g="0.599" b="0.165"/>
  <particlecolor i="16" r="1.0" g="0.669" b="0.143"/>
  <particlecolor i="17" r="1.0" g="0.517" b="0.114"/>
  <particlecolor i="18" r="1.0" g="0.522" b="0.255"/>
  <particlecolor i="19" r="1.0" g="0.675" b="0.116"/>
  <particlecolor i="20" r="1.0" g="0.588" b="0.174"/>
  <particlecolor i="21" r="1.0" g="0.507" b="0.105"/>
  <edgecolor i="0" r="0.3" g="0.85" b="0.8"/>
  <edgecolor i="1" r="0.55" g="0.75" b="1.0"/>
  <edgecolor i="2" r="0.3" g="0.85" b="0.8"/>
  <edgecolor i="3" r="0.55" g="0.75" b="1.0"/>
  <edgecolor i="4" r="0.3" g="0.85" b="0.8"/>
  <edgecolor i="5" r="0.55" g="0.75" b="1.0"/>
  <edgecolor i="6" r="0.3" g="0.85" b="0.8"/>
  <edgecolor i="7" r="0.55" g="0.75" b="1.0"/>
  <edgecolor i="8" r="0.3" g="0.85" b="0.8"/>
  <edgecolor i="9" r="0.55" g="0.75" b="1.0"/>
  <edgecolor i="10" r="0.3" g="0.85" b="0.8"/>
  <edgecolor i="11" r="0.55" g="0.75" b="1.0"/>
  <edgecolor i="12" r="0.3" g="0.85" b="0.8"/>
  <edgecolor i="13" r="0.55" g="0.75" b="1.0"/>
  <edgecolor i="14" r="0.3" g="0.85" b="0.8"/>
  <edgecolor i="15" r="0.55" g="0.75" b="1.0"/>
  <particlepath i="1" duration="0.993" r="0.35" g="0.62" b="1.0"/>
  <particlepath i="2" duration="2.399" r="0.6" g="0.85" b="0.9"/>
  <particlepath i="3" duration="1.5" r="0.35" g="0.6" b="0.65"/>
  <particlepath i="12" duration="0.45" r="1.0" g="0.52" b="0.299"/>
  <particlepath i="13" duration="0.45" r="1.0" g="0.432" b="0.134"/>
  <particlepath i="14" duration="0.45" r="1.0" g="0.473" b="0.101"/>
  <particlepath i="15" duration="0.45" r="1.0" g="0.479" b="0.165"/>
  <particlepath i="16" duration="0.45" r="1.0" g="0.535" b="0.143"/>
  <particlepath i="17" duration="0.45" r="1.0" g="0.414" b="0.114"/>
  <particlepath i="18" duration="0.45" r="1.0" g="0.418" b="0.255"/>
  <particlepath i="19" duration="0.45" r="1.0" g="0.54" b="0.116"/>
  <particlepath i="20" duration="0.45" r="1.0" g="0.47" b="0.174"/>
  <particlepath i="21" duration="0.45" r="1.0" g="0.406" b="0.105"/>
</scene>
