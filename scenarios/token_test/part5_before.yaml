# Token Test Part V (thesis §5.2.1, sequencing): "Before touching the white square, touch the blue
# square." — the blue square first, then the white square, nothing else.
name: token-part5-before
seed: 136
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Before touching the white square, touch the blue square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_blue_square, large_white_square], only: true, in_order: true}
  - {never: {said: "can't"}}
