# A fault: as the hand comes down to touch the red square it is moved 4 cm. The pointing fingertip
# goes below where the square's top was and feels nothing, so the hand stops above the table, goes
# out of the camera's way and looks again; the square is seen where it now is (a new schema: the
# old one is forgotten), the request is made once more, and the square is touched there.
name: fault-token-moved-before-the-tap
seed: 21
duration: 30
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}
events:
  - {at: 3.0, say: "Touch the red square."}
  - {when: {hand_near: large_red_square, within: 0.14}, move_object: {id: large_red_square, to: [0.33, -0.03]}}
expect:
  - {within: 30, touched: [large_red_square], only: true}
  - {never: {said: "can't"}}
