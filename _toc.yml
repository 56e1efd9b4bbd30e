# The only source of the book's order. Only chapters that exist are listed.
format: jb-book
root: book/index
parts:
  - caption: Introduction (document chapter 1)
    chapters:
      - file: book/01-introduction/01-course
      - file: book/01-introduction/02-vector-rate
  - caption: Exams (document chapter 2)
    chapters:
      - file: book/02-exams/01-midterm-p1
      - file: book/02-exams/02-midterm-p2
      - file: book/02-exams/03-final-p1
      - file: book/02-exams/04-final-p3
      - file: book/02-exams/05-final-p4
  - caption: Homework (document chapter 3)
    chapters:
      - file: book/03-homework/01-cart-pendulum
      - file: book/03-homework/02-cart-bar
      - file: book/03-homework/03-cart-spring-pendulum
      - file: book/03-homework/04-guided-block-pendulum
      - file: book/03-homework/05-cart-rolling-cylinder
      - file: book/03-homework/06-spin-stability
  - caption: Labs (document chapter 4)
    chapters:
      - file: book/04-labs/01-spring-pendulum
      - file: book/04-labs/02-slotted-disk
      - file: book/04-labs/03-slider-crank
      - file: book/04-labs/04-half-car
      - file: book/04-labs/05-car-trailer
  - caption: Verification and replay
    chapters:
      - file: book/errata
      - file: book/replay
  - caption: The source and the licence
    chapters:
      - file: book/course-page
      - file: book/licence
