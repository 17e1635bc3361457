<scene>
  <description text="Particle fountain: drops tagged teleport leave the spout at the origin, arc under gravity and, once they fall below y = -1.25 into the water of the basin, the ParticleFountain script (reference/scripts/particle_fountain.py) sends them back to the spout with a new random velocity and colour. The basin, its water, the column and the two lanterns bobbing on springs are untagged and are never teleported."/>
  <scenetag tag="ParticleFountain"/>
  <integrator type="symplectic-euler" dt="0.01"/>
  <duration time="20"/>
  <simplegravity fx="0" fy="-0.1"/>
  <backgroundcolor r="0.05" g="0.07" b="0.13"/>
  <particle m="1" px="0" py="-0.03" vx="0" vy="0" fixed="1" radius="0.035"/>
  <particle m="1" px="0" py="-1.3" vx="0" vy="0" fixed="1" radius="0.05"/>
  <particle m="1" px="-0.95" py="-1.2073" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="-0.76" py="-1.2983" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="-0.57" py="-1.369" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="-0.38" py="-1.4196" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="-0.19" py="-1.4499" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="0.0" py="-1.46" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="0.19" py="-1.4499" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="0.38" py="-1.4196" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="0.57" py="-1.369" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="0.76" py="-1.2983" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="0.95" py="-1.2073" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="-0.845" py="-1.26" vx="0" vy="0" fixed="1" radius="0.012"/>
  <particle m="1" px="0.845" py="-1.26" vx="0" vy="0" fixed="1" radius="0.012"/>
  <particle m="1" px="-1.15" py="0.05" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="-1.15" py="-1.0" vx="0.03" vy="0" fixed="0" radius="0.07"/>
  <particle m="1" px="1.15" py="0.05" vx="0" vy="0" fixed="1" radius="0.03"/>
  <particle m="1" px="1.15" py="-1.5" vx="-0.02" vy="0" fixed="0" radius="0.07"/>
  <particle m="0.01" px="0.12661" py="-0.59934" vx="0.02502" vy="-0.37146" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.50328" py="-0.667" vx="-0.09895" vy="-0.38545" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.14129" py="-0.22288" vx="-0.04903" vy="-0.22144" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.03524" py="0.10995" vx="0.02444" vy="0.00411" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.25247" py="-0.1596" vx="-0.09286" vy="-0.19464" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-4e-05" py="0.00216" vx="-0.00063" vy="0.03078" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.10841" py="-0.86083" vx="-0.02609" vy="-0.41493" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.00805" py="-0.32324" vx="0.00196" vy="-0.28424" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.00364" py="0.03214" vx="0.00155" vy="-0.10322" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.15112" py="-0.81534" vx="-0.03539" vy="-0.40445" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.08596" py="-0.44531" vx="0.02101" vy="-0.3134" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.09714" py="-1.16854" vx="-0.0195" vy="-0.48365" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.05998" py="0.0475" vx="0.07482" vy="0.01916" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.01402" py="-0.02859" vx="0.01394" vy="-0.0787" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.26492" py="-0.26286" vx="0.07681" vy="-0.24866" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.2802" py="-0.06129" vx="-0.09239" vy="-0.17185" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.01611" py="0.00803" vx="-0.09496" vy="0.03886" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.07326" py="-0.90125" vx="-0.01436" vy="-0.43177" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.12921" py="-0.65033" vx="-0.02892" vy="-0.36896" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.50177" py="-0.71269" vx="-0.09896" vy="-0.39407" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.4646" py="-0.69279" vx="-0.09715" vy="-0.38399" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.0603" py="0.00447" vx="-0.0603" vy="-0.04554" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.16517" py="-1.12289" vx="-0.03199" vy="-0.47564" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.02051" py="-0.52204" vx="0.00423" vy="-0.34999" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.00798" py="0.05231" vx="-0.01767" vy="0.09325" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.21403" py="-0.4039" vx="-0.0498" vy="-0.30887" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.03825" py="0.00296" vx="-0.03346" vy="-0.05456" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.21243" py="-0.43483" vx="0.06803" vy="-0.29538" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.11971" py="-0.03279" vx="-0.03867" vy="-0.16539" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.37862" py="-0.66674" vx="-0.08763" vy="-0.37035" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.46045" py="-0.88097" vx="0.08267" vy="-0.43666" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.11945" py="-0.07698" vx="-0.09394" vy="-0.12412" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.09128" py="0.03867" vx="-0.0922" vy="-0.01044" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.41782" py="-0.75082" vx="0.08767" vy="-0.39584" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.06035" py="-0.79854" vx="0.01488" vy="-0.39968" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.02" py="0.01036" vx="-0.03227" vy="-0.01429" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.05938" py="0.06436" vx="0.07256" vy="0.03774" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.05429" py="-0.32614" vx="0.01473" vy="-0.27278" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.13454" py="0.03464" vx="0.06478" vy="-0.08718" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.22206" py="-0.52485" vx="-0.0677" vy="-0.32402" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.05943" py="-0.20976" vx="-0.02414" vy="-0.2083" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.37062" py="-0.77709" vx="-0.07326" vy="-0.40656" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.10122" py="-0.09183" vx="-0.05699" vy="-0.14051" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.00671" py="0.01007" vx="0.01581" vy="0.00254" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.34301" py="-1.02164" vx="-0.07386" vy="-0.45219" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="0.05515" py="-0.19984" vx="0.02398" vy="-0.20188" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.38874" py="-0.63608" vx="-0.08064" vy="-0.37298" fixed="0" radius="0.022" tag="teleport"/>
  <particle m="0.01" px="-0.38544" py="-0.63372" vx="-0.08716" vy="-0.36442" fixed="0" radius="0.022" tag="teleport"/>
  <edge i="0" j="1" radius="0.02"/>
  <edge i="2" j="3" radius="0.025"/>
  <edge i="3" j="4" radius="0.025"/>
  <edge i="4" j="5" radius="0.025"/>
  <edge i="5" j="6" radius="0.025"/>
  <edge i="6" j="7" radius="0.025"/>
  <edge i="7" j="8" radius="0.025"/>
  <edge i="8" j="9" radius="0.025"/>
  <edge i="9" j="10" radius="0.025"/>
  <edge i="10" j="11" radius="0.025"/>
  <edge i="11" j="12" radius="0.025"/>
  <edge i="7" j="1" radius="0.02"/>
  <edge i="13" j="14" radius="0.012"/>
  <edge i="15" j="16" radius="0.008"/>
  <edge i="17" j="18" radius="0.008"/>
  <springforce edge="13" k="0.9" l0="1.19" b="0.05"/>
  <springforce edge="14" k="0.9" l0="1.19" b="0.05"/>
  <particlecolor i="0" r="0.75" g="0.8" b="0.9"/>
  <particlecolor i="1" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="2" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="3" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="4" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="5" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="6" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="7" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="8" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="9" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="10" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="11" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="12" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="13" r="0.25" g="0.5" b="0.85"/>
  <particlecolor i="14" r="0.25" g="0.5" b="0.85"/>
  <particlecolor i="15" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="16" r="1.0" g="0.78" b="0.3"/>
  <particlecolor i="17" r="0.55" g="0.6" b="0.7"/>
  <particlecolor i="18" r="1.0" g="0.78" b="0.3"/>
  <particlecolor i="19" r="0.419" g="0.475" b="0.905"/>
  <particlecolor i="20" r="0.601" g="0.477" b="0.459"/>
  <particlecolor i="21" r="0.665" g="0.997" b="0.844"/>
  <particlecolor i="22" r="0.37" g="0.709" b="0.283"/>
  <particlecolor i="23" r="0.938" g="0.722" b="0.636"/>
  <particlecolor i="24" r="0.394" g="0.769" b="0.4"/>
  <particlecolor i="25" r="0.366" g="0.451" b="0.91"/>
  <particlecolor i="26" r="0.806" g="0.319" b="0.656"/>
  <particlecolor i="27" r="0.699" g="0.294" b="0.541"/>
  <particlecolor i="28" r="0.535" g="0.984" b="0.692"/>
  <particlecolor i="29" r="0.363" g="0.58" b="0.43"/>
  <particlecolor i="30" r="0.411" g="0.754" b="0.475"/>
  <particlecolor i="31" r="0.884" g="0.959" b="0.928"/>
  <particlecolor i="32" r="0.946" g="0.664" b="0.385"/>
  <particlecolor i="33" r="0.532" g="0.558" b="0.43"/>
  <particlecolor i="34" r="0.661" g="0.492" b="0.813"/>
  <particlecolor i="35" r="0.342" g="0.975" b="0.743"/>
  <particlecolor i="36" r="0.508" g="0.693" b="0.763"/>
  <particlecolor i="37" r="0.932" g="0.363" b="0.95"/>
  <particlecolor i="38" r="0.353" g="0.564" b="0.861"/>
  <particlecolor i="39" r="0.635" g="0.794" b="0.42"/>
  <particlecolor i="40" r="0.51" g="0.961" b="0.68"/>
  <particlecolor i="41" r="0.583" g="0.985" b="0.637"/>
  <particlecolor i="42" r="0.685" g="0.57" b="0.909"/>
  <particlecolor i="43" r="0.572" g="0.64" b="0.963"/>
  <particlecolor i="44" r="0.788" g="0.722" b="0.979"/>
  <particlecolor i="45" r="0.288" g="0.41" b="0.937"/>
  <particlecolor i="46" r="0.609" g="0.696" b="0.744"/>
  <particlecolor i="47" r="0.721" g="0.726" b="0.388"/>
  <particlecolor i="48" r="0.861" g="0.797" b="0.335"/>
  <particlecolor i="49" r="0.642" g="0.937" b="0.285"/>
  <particlecolor i="50" r="0.436" g="0.391" b="0.675"/>
  <particlecolor i="51" r="0.758" g="0.266" b="0.483"/>
  <particlecolor i="52" r="0.744" g="0.708" b="0.393"/>
  <particlecolor i="53" r="0.97" g="0.891" b="0.288"/>
  <particlecolor i="54" r="0.72" g="0.848" b="0.485"/>
  <particlecolor i="55" r="0.825" g="0.912" b="0.398"/>
  <particlecolor i="56" r="0.322" g="0.746" b="0.724"/>
  <particlecolor i="57" r="0.792" g="0.9" b="0.92"/>
  <particlecolor i="58" r="0.411" g="0.673" b="0.959"/>
  <particlecolor i="59" r="0.743" g="0.326" b="0.535"/>
  <particlecolor i="60" r="0.533" g="0.529" b="0.655"/>
  <particlecolor i="61" r="0.593" g="0.311" b="0.815"/>
  <particlecolor i="62" r="0.822" g="0.348" b="0.35"/>
  <particlecolor i="63" r="0.452" g="0.48" b="0.875"/>
  <particlecolor i="64" r="0.913" g="0.532" b="0.783"/>
  <particlecolor i="65" r="0.869" g="0.756" b="0.528"/>
  <particlecolor i="66" r="0.393" g="0.45" b="0.652"/>
  <edgecolor i="0" r="0.55" g="0.6" b="0.7"/>
  <edgecolor i="1" r="0.55" g="0.6" b="0.7"/>
  <edgecolor i="2" r="0.55" g="0.6" b="0.7"/>
  <edgecolor i="3" r="0.55" g="0.6" b="0.7"/>
  <edgecolor i="4" r="0.55" g="0.6" b="0.7"/>
  <edgecolor i="5" r="0.55" g="0.6" b="0.7"/>
  <edgecolor i="6" r="0.55" g="0.6" b="0.7"/>
  <edgecolor i="7" r="0.55" g="0.6" b="0.7"/>
  <edgecolor i="8" r="0.55" g="0.6" b="0.7"/>
  <edgecolor i="9" r="0.55" g="0.6" b="0.7"/>
  <edgecolor i="10" r="0.55" g="0.6" b="0.7"/>
  <edgecolor i="11" r="0.55" g="0.6" b="0.7"/>
  <edgecolor i="12" r="0.25" g="0.5" b="0.85"/>
  <edgecolor i="13" r="0.7" g="0.7" b="0.6"/>
  <edgecolor i="14" r="0.7" g="0.7" b="0.6"/>
</scene>
