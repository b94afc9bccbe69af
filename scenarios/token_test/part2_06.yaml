# Token Test Part II (Section 1): touch the <size> <colour> <shape>: "Touch the large yellow
# square." — the hand touches exactly that token; others differ from it in one attribute only.
name: token-part2-06
seed: 115
duration: 22
motivations: [collision, social]
scene:
  board: {tokens: all, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the large yellow square."}
expect:
  - {said: "^okay$"}
  - {within: 20, touched: [large_yellow_square], only: true}
  - {never: {said: "can't"}}
