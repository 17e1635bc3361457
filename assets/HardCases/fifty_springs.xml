<scene>
  <description text="A particle (m=1) held by 50 springs (k=100, l0=1 each) to 50 fixed anchors evenly spaced on the unit circle, displaced to (0.05, 0.02): together they act like k = 2500 in every direction, omega = 50 rad/s, five times the 10 rad/s of one spring, so symplectic Euler needs h &lt; 2 / 50 = 0.04, not 2 / 10 = 0.2."/>
  <scenetag tag="HardCases"/>
  <integrator type="symplectic-euler" dt="0.01"/>
  <duration time="2"/>
  <particle m="1" px="0.05" py="0.02" vx="0" vy="0" fixed="0"/>
  <particle m="1" px="1" py="0" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.99211470131447788" py="0.12533323356430426" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.96858316112863108" py="0.24868988716485479" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.92977648588825146" py="0.36812455268467792" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.87630668004386358" py="0.48175367410171532" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.80901699437494745" py="0.58778525229247314" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.72896862742141155" py="0.68454710592868862" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.63742398974868975" py="0.77051324277578925" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.53582679497899655" py="0.84432792550201508" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.42577929156507266" py="0.90482705246601958" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.30901699437494745" py="0.95105651629515353" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.18738131458572474" py="0.98228725072868861" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.062790519529313527" py="0.99802672842827156" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.062790519529313402" py="0.99802672842827156" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.1873813145857246" py="0.98228725072868872" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.30901699437494712" py="0.95105651629515364" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.42577929156507272" py="0.90482705246601947" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.53582679497899688" py="0.84432792550201496" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.63742398974868975" py="0.77051324277578925" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.72896862742141133" py="0.68454710592868884" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.80901699437494734" py="0.58778525229247325" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.87630668004386358" py="0.48175367410171521" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.92977648588825135" py="0.36812455268467814" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.96858316112863097" py="0.24868988716485524" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.99211470131447776" py="0.12533323356430454" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-1" py="1.2246467991473532e-16" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.99211470131447788" py="-0.12533323356430429" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.96858316112863119" py="-0.24868988716485457" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.92977648588825146" py="-0.36812455268467792" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.87630668004386347" py="-0.48175367410171538" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.80901699437494778" py="-0.58778525229247269" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.72896862742141177" py="-0.68454710592868839" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.63742398974868952" py="-0.77051324277578936" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.53582679497899632" py="-0.8443279255020153" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.42577929156507216" py="-0.9048270524660198" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.30901699437494756" py="-0.95105651629515353" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.18738131458572463" py="-0.98228725072868872" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="-0.062790519529313207" py="-0.99802672842827156" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.062790519529312833" py="-0.99802672842827156" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.18738131458572427" py="-0.98228725072868872" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.30901699437494723" py="-0.95105651629515364" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.42577929156507183" py="-0.90482705246601991" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.53582679497899677" py="-0.84432792550201496" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.6374239897486893" py="-0.77051324277578959" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.72896862742141122" py="-0.68454710592868895" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.80901699437494734" py="-0.58778525229247336" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.87630668004386314" py="-0.4817536741017161" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.92977648588825146" py="-0.36812455268467786" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.96858316112863097" py="-0.24868988716485535" vx="0" vy="0" fixed="1"/>
  <particle m="1" px="0.99211470131447776" py="-0.12533323356430465" vx="0" vy="0" fixed="1"/>
  <edge i="0" j="1"/>
  <edge i="0" j="2"/>
  <edge i="0" j="3"/>
  <edge i="0" j="4"/>
  <edge i="0" j="5"/>
  <edge i="0" j="6"/>
  <edge i="0" j="7"/>
  <edge i="0" j="8"/>
  <edge i="0" j="9"/>
  <edge i="0" j="10"/>
  <edge i="0" j="11"/>
  <edge i="0" j="12"/>
  <edge i="0" j="13"/>
  <edge i="0" j="14"/>
  <edge i="0" j="15"/>
  <edge i="0" j="16"/>
  <edge i="0" j="17"/>
  <edge i="0" j="18"/>
  <edge i="0" j="19"/>
  <edge i="0" j="20"/>
  <edge i="0" j="21"/>
  <edge i="0" j="22"/>
  <edge i="0" j="23"/>
  <edge i="0" j="24"/>
  <edge i="0" j="25"/>
  <edge i="0" j="26"/>
  <edge i="0" j="27"/>
  <edge i="0" j="28"/>
  <edge i="0" j="29"/>
  <edge i="0" j="30"/>
  <edge i="0" j="31"/>
  <edge i="0" j="32"/>
  <edge i="0" j="33"/>
  <edge i="0" j="34"/>
  <edge i="0" j="35"/>
  <edge i="0" j="36"/>
  <edge i="0" j="37"/>
  <edge i="0" j="38"/>
  <edge i="0" j="39"/>
  <edge i="0" j="40"/>
  <edge i="0" j="41"/>
  <edge i="0" j="42"/>
  <edge i="0" j="43"/>
  <edge i="0" j="44"/>
  <edge i="0" j="45"/>
  <edge i="0" j="46"/>
  <edge i="0" j="47"/>
  <edge i="0" j="48"/>
  <edge i="0" j="49"/>
  <edge i="0" j="50"/>
  <springforce edge="0" k="100" l0="1"/>
  <springforce edge="1" k="100" l0="1"/>
  <springforce edge="2" k="100" l0="1"/>
  <springforce edge="3" k="100" l0="1"/>
  <springforce edge="4" k="100" l0="1"/>
  <springforce edge="5" k="100" l0="1"/>
  <springforce edge="6" k="100" l0="1"/>
  <springforce edge="7" k="100" l0="1"/>
  <springforce edge="8" k="100" l0="1"/>
  <springforce edge="9" k="100" l0="1"/>
  <springforce edge="10" k="100" l0="1"/>
  <springforce edge="11" k="100" l0="1"/>
  <springforce edge="12" k="100" l0="1"/>
  <springforce edge="13" k="100" l0="1"/>
  <springforce edge="14" k="100" l0="1"/>
  <springforce edge="15" k="100" l0="1"/>
  <springforce edge="16" k="100" l0="1"/>
  <springforce edge="17" k="100" l0="1"/>
  <springforce edge="18" k="100" l0="1"/>
  <springforce edge="19" k="100" l0="1"/>
  <springforce edge="20" k="100" l0="1"/>
  <springforce edge="21" k="100" l0="1"/>
  <springforce edge="22" k="100" l0="1"/>
  <springforce edge="23" k="100" l0="1"/>
  <springforce edge="24" k="100" l0="1"/>
  <springforce edge="25" k="100" l0="1"/>
  <springforce edge="26" k="100" l0="1"/>
  <springforce edge="27" k="100" l0="1"/>
  <springforce edge="28" k="100" l0="1"/>
  <springforce edge="29" k="100" l0="1"/>
  <springforce edge="30" k="100" l0="1"/>
  <springforce edge="31" k="100" l0="1"/>
  <springforce edge="32" k="100" l0="1"/>
  <springforce edge="33" k="100" l0="1"/>
  <springforce edge="34" k="100" l0="1"/>
  <springforce edge="35" k="100" l0="1"/>
  <springforce edge="36" k="100" l0="1"/>
  <springforce edge="37" k="100" l0="1"/>
  <springforce edge="38" k="100" l0="1"/>
  <springforce edge="39" k="100" l0="1"/>
  <springforce edge="40" k="100" l0="1"/>
  <springforce edge="41" k="100" l0="1"/>
  <springforce edge="42" k="100" l0="1"/>
  <springforce edge="43" k="100" l0="1"/>
  <springforce edge="44" k="100" l0="1"/>
  <springforce edge="45" k="100" l0="1"/>
  <springforce edge="46" k="100" l0="1"/>
  <springforce edge="47" k="100" l0="1"/>
  <springforce edge="48" k="100" l0="1"/>
  <springforce edge="49" k="100" l0="1"/>
</scene>
