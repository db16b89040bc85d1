# Jupyter Book 1.x configuration. The book is built from the repository root.
title: "Quaternions, Matrices and Euler Angles"
author: "The rotations book team, after an essay by Martin Velikov"
copyright: "2026"
only_build_toc_files: true
exclude_patterns:
  - _build
  - .venv
  - README.md
  - benchmarks
  - tests
  - .ci
  - tools
  - .pytest_cache
  - .hypothesis
  - .ruff_cache
  - "**.ipynb_checkpoints"

execute:
  execute_notebooks: cache
  # The cache path is overridden per version of src/ by book/_ext/rotbook.py, so that a
  # change to the package re-executes the chapters that import it.
  cache: _build/.jupyter_cache
  timeout: 600
  allow_errors: false
  stderr_output: severe
  raise_on_error: true

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist
    - substitution
    - attrs_inline
  # The conventions badge that opens every chapter, defined once here and placed with
  # {{ conventions }} on a line of its own (CONTRIBUTING "Opening and closing a chapter").
  myst_substitutions:
    conventions: |
      ```{margin} Conventions
      :class: rotbook-conventions

      Right-handed axes, active rotations $\mathbf{p}' = R\mathbf{p}$, radians; Hamilton
      quaternions $(w, x, y, z)$, $q$ and $-q$ the same turn; Euler strings as SciPy spells
      them ("ZYX" intrinsic, "xyz" extrinsic). All on the {ref}`conventions card <conventions>`.
      ```

bibtex_bibfiles:
  - book/references.bib
  - book/bib/audit.bib
  - book/bib/axis-angle.bib
  - book/bib/comparison.bib
  - book/bib/conventions.bib
  - book/bib/estimation.bib
  - book/bib/euler-angles.bib
  - book/bib/gimbal-lock.bib
  - book/bib/interpolation.bib
  - book/bib/kinematics.bib
  - book/bib/objects.bib
  - book/bib/parametrizations.bib
  - book/bib/quaternion-algebra.bib
  - book/bib/rotating-with-quaternions.bib
  - book/bib/transformations.bib

latex:
  latex_documents:
    targetname: book.tex

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""

repository:
  url: ""

html:
  use_issues_button: false
  use_repository_button: false
  use_edit_page_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true
  baseurl: ""
  comments:
    hypothesis: false
    utterances: false

sphinx:
  local_extensions:
    rotbook: book/_ext
  extra_extensions:
    - sphinx_proof
    - sphinx_exercise
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
  config:
    # MathJax 3 from the site itself (copied from sphinx-mathjax-offline by book/_ext/rotbook.py),
    # assembled from its components without the 430 KB context menu that tex-chtml.js bundles.
    # a11y/assistive-mml (8 KB) puts visually hidden MathML beside every formula, so screen
    # readers speak the mathematics instead of the glyphs CHTML draws.
    mathjax_path: mathjax/startup.js
    mathjax3_config:
      loader:
        load: ["input/tex-base", "[tex]/ams", "[tex]/newcommand", "[tex]/noundefined",
               "[tex]/require", "[tex]/autoload", "[tex]/configmacros", "[tex]/boldsymbol",
               "output/chtml", "a11y/assistive-mml"]
      tex:
        packages: {"[+]": ["ams", "newcommand", "noundefined", "require", "autoload",
                           "configmacros", "boldsymbol"]}
        tags: ams
    numfig: true
    math_numfig: true
    math_eqref_format: "({number})"
    bibtex_reference_style: author_year
    bibtex_default_style: plain
    nb_execution_show_tb: true
    nb_merge_streams: true
    # Markdown that code cells print (generated tables, {ref} and {cite} roles) is parsed as
    # MyST, like the pages themselves.
    nb_render_markdown_format: myst
    suppress_warnings: []
    # numpydoc type lines ("array_like, shape (..., 4)") are prose, not class names; with no
    # network there is no intersphinx for numpy either.
    nitpick_ignore_regex:
      - ["py:class", "(sympy|numpy)\\..*|\\d+ sympy\\..*|collections\\.abc\\..*|Symbol|Expr|iterable|mapping|sequences|[Tk]|n - 1|str to array_like|rotations\\.scenes\\._Item|them|[VE]|array_like|shape|ndarray|optional|sequence|callable|scalar|[nmNF]|\\d+|numpy\\..*|[{].*|.*[}]|\".*\"|'.*'"]
      - ["py:func", "sympy\\..*|algebra\\..*"]
      # Module constants (I, J, K, EULER_SEQUENCES, ...) are named in docstrings but have no
      # docstrings of their own for autodoc to document.
      - ["py:data", "[A-Z_]+"]
      - ["py:mod", "opcount"]
    # The numpydoc type lines give shapes; expanded ArrayLike unions would only add noise.
    autodoc_typehints: none
    autodoc_member_order: bysource
    napoleon_numpy_docstring: true
    napoleon_google_docstring: false
    html_context:
      default_mode: auto
    html_show_copyright: false
    html_last_updated_fmt: ""
    html_theme_options:
      use_download_button: true
      use_fullscreen_button: false
      navigation_with_keys: false
