# Python environment of every rule, for `snakemake --use-conda` (untested here: this project's
# machines have no conda; the default set-up is `bash .ci/install`). LIGGGHTS itself is not on
# conda-forge in version 3.8: it comes from the system (Debian package liggghts).
channels: [conda-forge]
dependencies:
  - python=3.11
  - numpy=2.4.6
  - scipy=1.17.1
  - pandas=3.1.2
  - matplotlib=3.11.2
  - pyyaml
  - sympy=1.14.0
  - jinja2=3.1.6
  - pip
  - pip:
      - -e ../..
