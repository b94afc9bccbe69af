# A correction (thesis §5.2.2): "Touch the blue block." … "No, the red block." — the running
# plan is revised: the robot touches the red block, never the blue one, and says nothing of
# the abandoned request.
name: token-correction
seed: 7
duration: 25
motivations: [collision, social]
scene:
  objects:
    - {id: blue_block, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.1, at: [0.50, -0.14]}
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.1, at: [0.42, 0.16]}
events:
  - {at: 2.0, say: "Touch the blue block."}
  - {at: 5.0, say: "No, the red block."}
expect:
  - {within: 22, touched: [red_block]}
  - {never: {touched: [blue_block]}}
  - {never: {said: "can't"}}
