# Token Test Part V (thesis §5.2.1, sequencing): "First touch the large red square and then touch
# the large white circle." — the large red square first, then the large white circle, nothing
# else.
name: token-part5-first-sizes
seed: 141
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: all, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "First touch the large red square and then touch the large white circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_red_square, large_white_circle], only: true, in_order: true}
  - {never: {said: "can't"}}
