# A fault: two seconds of fingertip force spikes (5–30 N, on a quarter of the readings)
# from the moment the hand closes on the green block. The grip loop bounds each tick's error by
# the force it wants (hal/hand.cpp), so a spike cannot drop the grip; the weight is the median
# load over the lift, so spikes do not make the block heavy; the block is lifted.
name: fault-force-spikes
seed: 308
duration: 30
motivations: [collision, social]
scene:
  objects:
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.45, -0.10]}
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.45, 0.12]}
events:
  - {at: 2.0, say: "Pick up the green block."}
  - {when: {active: CloseHand}, fault: {force_spikes: 2.0}}
expect:
  - {within: 29, lifted: green_block}
  - {never: {lifted: red_block}}
  - {moved: red_block, max: 0.02}
  - {schemas: [2, 2]}
  - {never: {said: "can't"}}
