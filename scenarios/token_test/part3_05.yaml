# Token Test Part III (Section 2): touch the <colour> <shape> and the <colour> <shape>: "Touch the
# white circle and the red circle." — the hand touches exactly those two, in the order said.
name: token-part3-05
seed: 124
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the white circle and the red circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_white_circle, large_red_circle], only: true, in_order: true}
  - {never: {said: "can't"}}
