# A fault: the red block is taken away while the hand reaches to touch it. The pointing fingertip
# goes below where the block's top was and feels nothing, so the hand stops above the table, goes
# out of the camera's way and looks again; the block's schema is forgotten (it is gone), the
# robot looks for a red block once more, finds none, and says so.
name: fault-removed-while-reaching
seed: 304
duration: 24
motivations: [collision, social]
scene:
  objects:
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.45, -0.10]}
    - {id: blue_block, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.45, 0.12]}
events:
  - {at: 2.0, say: "Touch the red block."}
  - {when: {hand_near: red_block, within: 0.15}, remove_object: red_block}
expect:
  - {never: {touched: [blue_block]}}
  - {within: 23, said: "^I can't find the red block$"}
  - {never: {touched: [red_block]}}
  - {schemas: [1, 1]}
