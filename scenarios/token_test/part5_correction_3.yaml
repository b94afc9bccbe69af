# Token Test Part V (thesis §5.2.2, a correction): "Touch the red square." … "No, the red circle."
# — the running plan is revised: the hand touches the red circle and nothing else.
name: token-part5-correction-3
seed: 144
duration: 24
motivations: [collision, social]
scene:
  objects:
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.56, -0.05], yaw: 0.5}
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.56, -0.15]}
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.56, 0.15], yaw: 0.2}
    - {id: large_green_circle, shape: cylinder, radius: 0.03, length: 0.03, color: green, mass: 0.08, at: [0.40, 0.15]}
    - {id: large_yellow_circle, shape: cylinder, radius: 0.03, length: 0.03, color: yellow, mass: 0.08, at: [0.40, 0.05]}
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.40, -0.05], yaw: -0.4}
events:
  - {at: 2.0, say: "Touch the red square."}
  - {at: 4.5, say: "No, the red circle."}
expect:
  - {within: 22, touched: [large_red_circle], only: true}
  - {never: {said: "can't"}}
