# A fault: two seconds of heavy pixel noise (spurious blobs) while the robot reaches to
# touch the red block. Regions born of the noise last too short to become schemas; the touch
# lands on the red block only, and afterwards the robot believes in the two blocks it had.
name: fault-noise-burst
seed: 302
duration: 22
motivations: [collision, social]
scene:
  objects:
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.45, -0.10]}
    - {id: blue_block, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.45, 0.12]}
events:
  - {at: 2.0, say: "Touch the red block."}
  - {at: 4.0, fault: {noise_burst: 2.0}}
expect:
  - {within: 20, touched: [red_block], only: true}
  - {schemas: [2, 2]}
  - {never: {said: "can't"}}
