# Token Test Part V (thesis §5.2, §4.9): "Put the green square on top of the white circle." — a
# square on a flat-topped disc (6 cm across, 3 cm high): PutDown feels it rest on the disc's top;
# nothing else moves.
name: token-part5-put-on-top-of
seed: 241
duration: 32
motivations: [collision, social]
scene:
  objects:
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.52, 0.10], yaw: 0.3}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.42, -0.08]}
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.40, 0.16]}
events:
  - {at: 2.0, say: "Put the green square on top of the white circle."}
expect:
  - {said: "^okay$"}
  - {relation: [large_green_square, on, large_white_circle]}
  - {moved: large_white_circle, max: 0.02}
  - {moved: large_red_square, max: 0.02}
  - {never: {said: "can't"}}
