format: jb-book
root: book/intro
parts:
  - caption: Getting started
    chapters:
      - file: book/how-to-use
      - file: book/notation
  - caption: "Chapter 1: Introduction"
    chapters:
      - file: chapters/ch01_vibration/01_sdof_free
      - file: chapters/ch01_vibration/02_sdof_forced
      - file: chapters/ch01_vibration/03_two_dof
      - file: chapters/ch01_vibration/04_continuous_beam
      - file: chapters/ch01_vibration/05_lagrange_modal
  - caption: Back matter
    chapters:
      - file: book/bibliography
