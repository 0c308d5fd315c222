# expect: 2 aliases expand
gaitnet: 1
name: bomb
lol: &a [x,x,x,x,x,x,x,x,x]
l0: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]
l1: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]
l2: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c]
l3: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d]
l4: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e]
l5: &g [*f,*f,*f,*f,*f,*f,*f,*f,*f]
l6: &h [*g,*g,*g,*g,*g,*g,*g,*g,*g]
l7: &i [*h,*h,*h,*h,*h,*h,*h,*h,*h]
behaviors: []
links: []
