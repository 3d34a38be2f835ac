-- Settings `glsandbox test` hands to its busted output handler.
return {tap = false}
