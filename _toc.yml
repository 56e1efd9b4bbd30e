# The only source of the book's order. Only chapters that exist are listed.
format: jb-book
root: book/index
parts:
  - caption: Introduction (document chapter 1)
    chapters:
      - file: book/01-introduction/01-course
  - caption: Labs (document chapter 4)
    chapters:
      - file: book/04-labs/01-spring-pendulum
  - caption: Verification and replay
    chapters:
      - file: book/errata
      - file: book/replay
