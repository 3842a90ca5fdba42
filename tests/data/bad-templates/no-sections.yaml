title: no sections
