# Token Test-like sequencing (thesis §5.2.1): "Before touching the green block, touch the red
# block." — the order is the one meant, not the one said.
name: token-before
seed: 6
duration: 40
motivations: [collision, social]
scene:
  objects:
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.1, at: [0.42, 0.16]}
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.1, at: [0.48, -0.14]}
    - {id: blue_block, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.1, at: [0.55, 0.02]}
events:
  - {at: 2.0, say: "Before touching the green block, touch the red block."}
expect:
  - {within: 38, touched: [red_block, green_block], in_order: true, only: true}
  - {never: {said: "can't"}}
