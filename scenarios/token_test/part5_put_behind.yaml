# Token Test Part V (thesis §5.2, Section 4; §4.9): "Put the green square behind the white
# circle." — the square is carried to a place 15 cm behind the white circle from the robot's point
# of view and let go there; nothing else moves.
name: token-part5-put-behind
seed: 200
duration: 32
motivations: [collision, social]
scene:
  objects:
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.45, 0.16], yaw: -0.0}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.40, 0.00]}
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.42, -0.16]}
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.58, -0.16], yaw: 0.1}
events:
  - {at: 2.0, say: "Put the green square behind the white circle."}
expect:
  - {said: "^okay$"}
  - {relation: [large_green_square, behind, large_white_circle]}
  - {distance: [large_green_square, large_white_circle], min: 0.08, max: 0.22}
  - {moved: large_white_circle, max: 0.03}
  - {moved: large_red_circle, max: 0.03}
  - {moved: large_blue_square, max: 0.03}
  - {never: {said: "can't"}}
