# A fault: the camera gives no frames for 5 s just as the hand closes on the block it
# was told to pick up. The grasp goes on by touch; once frames come back the beliefs recover —
# the same two object schemas, no new ones for the same blocks — and the block is lifted.
name: fault-camera-dropout-5s
seed: 301
duration: 30
motivations: [collision, social]
scene:
  objects:
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.45, -0.10]}
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.45, 0.12]}
events:
  - {at: 2.0, say: "Pick up the green block."}
  - {when: {active: CloseHand}, fault: {camera_dropout: 5.0}}
expect:
  - {within: 29, lifted: green_block}
  - {never: {lifted: red_block}}
  - {moved: red_block, max: 0.02}
  - {schemas: [2, 2]}
  - {never: {said: "can't"}}
