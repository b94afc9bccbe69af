# Token Test Part III (Section 2): touch the <colour> <shape> and the <colour> <shape>: "Touch the
# white square and the green square." — the hand touches exactly those two, in the order said.
name: token-part3-02
seed: 121
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the white square and the green square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_white_square, large_green_square], only: true, in_order: true}
  - {never: {said: "can't"}}
