format: jb-book
root: book/intro
parts:
  - caption: The paper, section by section
    chapters:
      - file: notebooks/01_interference_fit
      - file: notebooks/02_dual_rotor_model
      - file: notebooks/03_stiffness_verification
      - file: notebooks/04_interval_transients
      - file: notebooks/05_steady_unbalance
      - file: notebooks/06_speed_ratio
      - file: notebooks/07_explorers
  - caption: Beyond the reproduction
    chapters:
      - file: notebooks/08_identifiability
      - file: notebooks/09_beyond_the_paper
  - caption: Reference
    chapters:
      - file: book/reproduction
      - file: book/paper_audit
      - file: book/assumptions
      - file: book/model_files
      - file: book/errata
      - file: book/architecture
      - file: notebooks/10_benchmarks
      - file: book/api
      - file: book/notation
      - file: book/glossary
      - file: book/references
