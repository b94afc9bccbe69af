# Token Test Part III (Section 2): touch the <colour> <shape> and the <colour> <shape>: "Touch the
# white square and the yellow circle." — the hand touches exactly those two, in the order said.
name: token-part3-03
seed: 122
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the white square and the yellow circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_white_square, large_yellow_circle], only: true, in_order: true}
  - {never: {said: "can't"}}
