# Token Test Part V (thesis §5.2.2, a correction): "Touch the yellow square." … "No, the green
# circle." — the running plan is revised: the hand touches the green circle and nothing else.
name: token-part5-correction-2
seed: 143
duration: 24
motivations: [collision, social]
scene:
  objects:
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.40, 0.05], yaw: -0.1}
    - {id: large_green_circle, shape: cylinder, radius: 0.03, length: 0.03, color: green, mass: 0.08, at: [0.56, -0.15]}
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.40, -0.15], yaw: 0.3}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.56, 0.05]}
    - {id: large_yellow_circle, shape: cylinder, radius: 0.03, length: 0.03, color: yellow, mass: 0.08, at: [0.48, -0.05]}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.48, 0.05], yaw: 0.5}
events:
  - {at: 2.0, say: "Touch the yellow square."}
  - {at: 4.5, say: "No, the green circle."}
expect:
  - {within: 22, touched: [large_green_circle], only: true}
  - {never: {said: "can't"}}
