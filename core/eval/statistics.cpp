// placeholder: implemented by the owner of core/eval
