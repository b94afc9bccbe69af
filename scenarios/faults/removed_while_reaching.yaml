# Issue 10, a fault: the red block is taken away while the hand reaches to touch it. The
# fingertips come down on the table, where a block this wide would have stopped them higher, so
# the tap fails with that reason, spoken; the hand goes home, and the block's schema is forgotten.
name: fault-removed-while-reaching
seed: 304
duration: 20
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
  - {within: 19, said: "^I can't do that"}
  - {schemas: [1, 1]}
