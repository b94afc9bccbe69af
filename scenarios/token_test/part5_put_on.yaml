# Token Test Part V (thesis §5.2, Section 4 asks for a stack; §4.9): "Put the red square on the
# blue square." — the place is the blue square's top; the hand carries the red square over it and
# lowers it until the fingertips feel it come to rest there (PutDown), then lets go; vision then
# locates the red square on the blue one's top (its `support`); nothing else moves.
name: token-part5-put-on
seed: 240
duration: 32
motivations: [collision, social]
scene:
  objects:
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.45, 0.14]}
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.45, -0.04]}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.56, -0.16]}
events:
  - {at: 2.0, say: "Put the red square on the blue square."}
expect:
  - {said: "^okay$"}
  - {relation: [large_red_square, on, large_blue_square]}
  - {moved: large_blue_square, max: 0.02}
  - {moved: large_white_circle, max: 0.02}
  - {never: {said: "can't"}}
