# Token Test Part II (Section 1): touch the <size> <colour> <shape>: "Touch the small blue
# circle." — the hand touches exactly that token; others differ from it in one attribute only.
name: token-part2-05
seed: 114
duration: 22
motivations: [collision, social]
scene:
  board: {tokens: all, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the small blue circle."}
expect:
  - {said: "^okay$"}
  - {within: 20, touched: [small_blue_circle], only: true}
  - {never: {said: "can't"}}
