# Token Test, sections 1-3 (thesis §5.2.1): "Touch the red block and the green block." — a
# conjunction makes a sequential plan: one tap, then the other.
name: token-touch-two
seed: 5
duration: 40
motivations: [collision, social]
scene:
  objects:
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.1, at: [0.42, 0.16]}
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.1, at: [0.48, -0.14]}
    - {id: blue_block, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.1, at: [0.55, 0.02]}
events:
  - {at: 2.0, say: "Touch the red block and the green block."}
expect:
  - {said: "^okay$"}
  - {within: 38, touched: [red_block, green_block], in_order: true}
  - {never: {touched: [blue_block]}}
  - {never: {said: "can't"}}
