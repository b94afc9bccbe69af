# Token Test Part I (thesis §5.2, Section 1 without sizes): touch the <colour> <shape>: "Touch the
# blue square." — the hand touches exactly that token; others differ from it in one attribute
# only.
name: token-part1-03
seed: 102
duration: 22
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the blue square."}
expect:
  - {said: "^okay$"}
  - {within: 20, touched: [large_blue_square], only: true}
  - {never: {said: "can't"}}
